/// @brief Finding and reading another process's X11 window in tests (under tests/support/xvfb.hpp).
/// Include after gtest and the project's headers: Xlib's macros (None, Bool, Status) break them.
#pragma once

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace wifixr::test {

/// Makes X protocol errors of this process harmless (Xlib's default handler exits the process): a
/// window of another process may go away between finding it and reading or messaging it. Call
/// once before talking to the server.
inline void tolerate_x_errors() {
  XSetErrorHandler([](Display*, XErrorEvent*) -> int { return 0; });
}

/// Sends window `w` a key press or release of `sym`, as the user's keyboard would (queued: the
/// caller flushes or syncs).
inline void send_key_event(Display* d, Window w, KeySym sym, bool press) {
  XEvent ev{};
  ev.xkey.type = press ? KeyPress : KeyRelease;
  ev.xkey.display = d;
  ev.xkey.window = w;
  ev.xkey.root = DefaultRootWindow(d);
  ev.xkey.keycode = XKeysymToKeycode(d, sym);
  ev.xkey.same_screen = 1;
  XSendEvent(d, w, 1, press ? KeyPressMask : KeyReleaseMask, &ev);
}

/// The first window below `w` (depth first, `w` included) titled `title`; 0 when there is none.
inline Window find_window(Display* d, Window w, const char* title) {
  char* name = nullptr;
  if (XFetchName(d, w, &name) && name) {
    const bool match = std::strcmp(name, title) == 0;
    XFree(name);
    if (match) return w;
  }
  Window root = 0, parent = 0, *children = nullptr;
  unsigned n = 0;
  Window found = 0;
  if (XQueryTree(d, w, &root, &parent, &children, &n)) {
    for (unsigned i = 0; i < n && !found; ++i) found = find_window(d, children[i], title);
    if (children) XFree(children);
  }
  return found;
}

/// The pixels of window `w`'s region (`x`, `y`, `width`×`height`) as 8-bit RGB, row-major; empty
/// when the server refused (the window is gone or the region is outside it).
inline std::vector<std::uint8_t> window_rgb(Display* d, Window w, int x, int y, unsigned width,
                                            unsigned height) {
  XImage* img = XGetImage(d, w, x, y, width, height, AllPlanes, ZPixmap);
  std::vector<std::uint8_t> rgb;
  if (!img) return rgb;
  rgb.reserve(std::size_t(width) * height * 3);
  for (unsigned r = 0; r < height; ++r)
    for (unsigned c = 0; c < width; ++c) {
      const unsigned long p = XGetPixel(img, int(c), int(r));
      rgb.push_back(std::uint8_t((p >> 16) & 0xff));
      rgb.push_back(std::uint8_t((p >> 8) & 0xff));
      rgb.push_back(std::uint8_t(p & 0xff));
    }
  XDestroyImage(img);
  return rgb;
}

}  // namespace wifixr::test
