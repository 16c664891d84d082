/*
 * TITAN-3D inside the server: the request handlers shared by the native
 * (titan3d.c) and byte-swapped (titan3d_swap.c) dispatchers.
 */
#ifndef TITAN3D_EXT_H
#define TITAN3D_EXT_H

#include "dixstruct.h"

int ProcTitan3DQueryVersion(ClientPtr client);
int ProcTitan3DGetStatistics(ClientPtr client);
int ProcTitan3DResetStatistics(ClientPtr client);
int ProcTitan3DGetMonitorImage(ClientPtr client);
int ProcTitan3DGetRequestStatistics(ClientPtr client); /* titan3d_query.c */
int ProcTitan3DDispatch(ClientPtr client);
int SProcTitan3DDispatch(ClientPtr client);

#endif
