#!/usr/bin/env bash
# Compiler and linker launcher that measures every translation unit and link of a build.
# Appends one line per command to $PCP_TIME_LOG (an absolute path; default
# /tmp/pcp_build_times.log): start (epoch s), user CPU s, system CPU s, peak RSS (KB), wall s,
# output file. Use:
#   cmake -B build -DCMAKE_CXX_COMPILER_LAUNCHER=$PWD/cmake/pcp_time_launcher.sh \
#                  -DCMAKE_CXX_LINKER_LAUNCHER=$PWD/cmake/pcp_time_launcher.sh
#   PCP_TIME_LOG=$PWD/times.log cmake --build build -j1
#   sort -k2 -g -r times.log | awk '{printf "%7.1f s %5.2f GB %s\n", $2+$3, $4/1048576, $6}'
# CPU seconds barely depend on the load of the machine; wall seconds do.
set -euo pipefail
log="${PCP_TIME_LOG:-/tmp/pcp_build_times.log}"
out=""
prev=""
for a in "$@"; do
  if [ "$prev" = "-o" ]; then out="$a"; fi
  prev="$a"
done
exec /usr/bin/time -a -o "$log" -f "$(date +%s) %U %S %M %e ${out:-?}" "$@"
