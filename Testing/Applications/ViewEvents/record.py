#!/usr/bin/python3
"""Records the interaction sessions that TestViewPlayback plays back.

Each session is made the way a person makes it: `geosketch view MAP --record
SESSION.log` opens its window on the X display, and the mouse and keys are
driven through the X server (XTest), so the log is what
vtkInteractorEventRecorder wrote while the window responded. Run it again
when the window's layout changes (sizes, slider places, the first cut):

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" Testing/Applications/ViewEvents/record.py \
        build/bin/geosketch Data/maps/fig10-normal-fault.json Testing/Applications/ViewEvents

With no window manager the window's top-left corner is the screen's, so the
positions below are pixels of the 1200x900 window, from its top-left corner.
"""
import ctypes
import os
import subprocess
import sys
import time

x11 = ctypes.cdll.LoadLibrary("libX11.so.6")
xtst = ctypes.cdll.LoadLibrary("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XFlush.argtypes = [ctypes.c_void_p]
x11.XStringToKeysym.restype = ctypes.c_ulong
x11.XStringToKeysym.argtypes = [ctypes.c_char_p]
x11.XKeysymToKeycode.restype = ctypes.c_ubyte
x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]

display = x11.XOpenDisplay(None)
if not display:
    sys.exit("no X display: run under xvfb-run")


def pause():
    x11.XFlush(display)
    time.sleep(0.05)


def move(x, y):
    xtst.XTestFakeMotionEvent(display, -1, x, y, 0)
    pause()


def drag(start, end, steps=12):
    """Left button pressed at `start`, moved in steps to `end`, released."""
    move(*start)
    xtst.XTestFakeButtonEvent(display, 1, True, 0)
    pause()
    for k in range(1, steps + 1):
        move(round(start[0] + (end[0] - start[0]) * k / steps), round(start[1] + (end[1] - start[1]) * k / steps))
    xtst.XTestFakeButtonEvent(display, 1, False, 0)
    pause()


def key(name):
    code = x11.XKeysymToKeycode(display, x11.XStringToKeysym(name.encode()))
    xtst.XTestFakeKeyEvent(display, code, True, 0)
    pause()
    xtst.XTestFakeKeyEvent(display, code, False, 0)
    pause()


# What each session does, in window pixels (1200x900, from the top left).
# The first cut is the vertical plane y = 500 with the southern half removed;
# the sliders' tubes run from x = 48 to 360 (gap at y = 810, from 0 to a
# quarter of the model's height; z scale at y = 702, from 0.5 to 5).
SESSIONS = {
    # The plane pressed away from its handle and arrow, dragged up and to the
    # left (away from the arrow): the cut moves north.
    "move-plane": lambda: drag((470, 390), (360, 300)),
    # Key c (the cut off: the whole block), then the gap slider's knob
    # dragged to about four fifths of its range.
    "gap": lambda: (move(600, 450), key("c"), drag((65, 810), (300, 810))),
    # The z scale slider's knob dragged from 1 to about 1.7 (the camera stays:
    # more would leave the window).
    "zscale": lambda: drag((96, 702), (130, 702)),
    # Key c: the cut (and the plane widget) off.
    "cut-off": lambda: (move(600, 450), key("c")),
}


def record(geosketch, map_path, folder, name):
    log = os.path.join(folder, name + ".log")
    view = subprocess.Popen([geosketch, "view", map_path, "--resolution", "40x40x15", "--record", log],
                            stderr=subprocess.PIPE, text=True)
    for line in view.stderr:
        if "window open" in line:
            break
    time.sleep(1.0)
    SESSIONS[name]()
    time.sleep(0.5)
    move(1100, 820)  # off the widgets, so none is highlighted at the end
    key("q")  # ends the recording and the session
    view.wait(timeout=30)
    if view.returncode != 0:
        sys.exit(name + ": view exited with " + str(view.returncode))
    print("recorded", log)


if __name__ == "__main__":
    geosketch, map_path, folder = sys.argv[1:4]
    for name in sys.argv[4:] or SESSIONS:
        record(geosketch, map_path, folder, name)
