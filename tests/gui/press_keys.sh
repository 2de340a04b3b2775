#!/bin/sh
# Runs `flumelab gui ...` (the arguments) in the current X display and works it from the keyboard
# with xdotool (real X input events): Space pauses, S three times steps, Ctrl+Q closes the window.
# Its standard output (the GUI logs every action) goes to $GUI_LOG.
"$@" > "$GUI_LOG" 2>&1 &
gui=$!
window=""
for i in $(seq 1 600); do
  window=$(xdotool search --name '^flumelab$' 2>/dev/null | head -1)
  [ -n "$window" ] && break
  sleep 0.1
done
[ -z "$window" ] && { echo "press_keys: no flumelab window" >&2; kill $gui; exit 3; }
sleep 3                                   # the case built and running
xdotool mousemove --window "$window" 600 300
xdotool windowfocus --sync "$window"
xdotool key space
sleep 1.5
for k in 1 2 3; do xdotool key s; sleep 0.7; done
sleep 1
xdotool key ctrl+q
( sleep 60; kill $gui 2>/dev/null ) &  # a window that does not close fails the test, not the suite
watchdog=$!
wait $gui
status=$?
kill $watchdog 2>/dev/null
exit $status
