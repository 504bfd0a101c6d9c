#!/bin/sh
# Runs a viewer test program with an X server for it when xvfb-run exists (GLFW needs one; EGL
# surfaceless does not). Without xvfb-run the program runs as it is and skips (77) if it finds
# no OpenGL context.
if command -v xvfb-run >/dev/null 2>&1; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
fi
echo "run_headless.sh: xvfb-run not found (Debian's xvfb); trying without an X server" >&2
exec "$@"
