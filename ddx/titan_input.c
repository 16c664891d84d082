/*
 * Input: like Xvfb, a virtual core pointer (three buttons, two relative
 * axes) and keyboard (the XKB default keymap) that only XTEST drives. The
 * Stardent's own keyboard and mouse hang off the host, not the board, so
 * nothing here is modelled on the paper.
 */
#ifdef HAVE_DIX_CONFIG_H
#include <dix-config.h>
#endif

#include <X11/X.h>
#include <X11/Xproto.h>

#include "exevents.h"
#include "extinit.h"
#include "inputstr.h"
#include "mi.h"
#include "mipointer.h"
#include "scrnintstr.h"
#include "xkbsrv.h"
#include "xserver-properties.h"

#define TITAN_BUTTONS 3
#define TITAN_AXES 2

void
ProcessInputEvents(void)
{
	mieqProcessInputEvents();
}

void
DDXRingBell(int volume, int pitch, int duration)
{
}

static void
device_set_on(DeviceIntPtr dev, int what)
{
	if (what == DEVICE_ON)
		dev->public.on = TRUE;
	else if (what == DEVICE_OFF)
		dev->public.on = FALSE;
}

static int
keyboard_proc(DeviceIntPtr dev, int what)
{
	if (what == DEVICE_INIT)
		return InitKeyboardDeviceStruct(dev, NULL, NULL, NULL)
			? Success : BadAlloc;
	device_set_on(dev, what);
	return Success;
}

static int
pointer_proc(DeviceIntPtr dev, int what)
{
	if (what == DEVICE_INIT) {
		BYTE map[TITAN_BUTTONS + 1] = { 0, 1, 2, 3 };
		Atom buttons[TITAN_BUTTONS] = {
			XIGetKnownProperty(BTN_LABEL_PROP_BTN_LEFT),
			XIGetKnownProperty(BTN_LABEL_PROP_BTN_MIDDLE),
			XIGetKnownProperty(BTN_LABEL_PROP_BTN_RIGHT),
		};
		Atom axes[TITAN_AXES] = {
			XIGetKnownProperty(AXIS_LABEL_PROP_REL_X),
			XIGetKnownProperty(AXIS_LABEL_PROP_REL_Y),
		};

		return InitPointerDeviceStruct(&dev->public, map,
					       TITAN_BUTTONS, buttons,
					       (PtrCtrlProcPtr)NoopDDA,
					       GetMotionHistorySize(),
					       TITAN_AXES, axes)
			? Success : BadAlloc;
	}
	device_set_on(dev, what);
	return Success;
}

static void
add_device(DeviceProc proc, const char *type, const char *name)
{
	DeviceIntPtr dev = AddInputDevice(serverClient, proc, TRUE);

	if (!dev)
		FatalError("Xtitan: cannot add the %s device\n", name);
	AssignTypeAndName(dev, MakeAtom(type, strlen(type), TRUE), name);
}

void
InitInput(int argc, char *argv[])
{
	add_device(pointer_proc, XI_MOUSE, "Xtitan mouse");
	add_device(keyboard_proc, XI_KEYBOARD, "Xtitan keyboard");
	if (!mieqInit())
		FatalError("Xtitan: cannot create the input event queue\n");
}

void
CloseInput(void)
{
	mieqFini();
}
