#!/bin/sh
# Called from a LIGGGHTS input through `shell` (rank 0 only, via system()):
#   cpustamp.sh FILE LABEL
# appends "LABEL PID UTIME STIME CLK_TCK" for the nearest ancestor process
# whose name starts with "liggghts" (the rank-0 process that runs the input),
# so that the benchmark can report the CPU time of the timed run next to
# LIGGGHTS' wall-clock "Loop time" (CPU time is far less sensitive to other
# jobs on a shared machine).
pid=$PPID
while [ "$pid" -gt 1 ]; do
  case "$(cat /proc/$pid/comm)" in liggghts*) break ;; esac
  pid=$(cut -d' ' -f4 "/proc/$pid/stat")
done
echo "$2 $pid $(cut -d' ' -f14,15 "/proc/$pid/stat") $(getconf CLK_TCK)" >> "$1"
