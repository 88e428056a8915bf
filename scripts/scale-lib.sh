# Helpers shared by scripts/scale.sh and scripts/scale-sparse.sh (sourced, not run):
# reading /usr/bin/time -v and adjust's timing line, and running the adjustments.
field() {  # field FILE "label": the value after "label: " in /usr/bin/time -v output
  sed -n "s/^[[:space:]]*$2: //p" "$1"
}
seconds() {  # h:mm:ss or m:ss.ss -> seconds
  awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; print s }'
}
median() {
  sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
gib() { echo "$1 / 1048576" | bc -l; }  # kB -> GiB
timing() {  # timing FILE REGEX: the number captured by REGEX in adjust's timing line
  sed -n "s/^timing: .*$2.*/\1/p" "$1"
}
# adjust_runs BIN SET DIR: REPS (default 1) adjustments of SET under /usr/bin/time -v,
# outputs in DIR/adjust.out.k and DIR/adjust.time.k (THREADS and SCHUR passed when set).
adjust_runs() {
  local rep
  for rep in $(seq 1 "${REPS:-1}"); do
    rm -rf "$3/adjust"
    /usr/bin/time -v "$1" adjust --dataset="$2" --out="$3/adjust" \
      --compare=false ${THREADS:+--threads="$THREADS"} ${SCHUR:+--schur_step="$SCHUR"} \
      >"$3/adjust.out.$rep" 2>"$3/adjust.time.$rep"
  done
}
# adjust_columns DIR: the table cells of adjust_runs' outputs, "|"-separated: wall s and
# CPU s (medians), iterations, s per iteration (median), linear solver s, covariance s,
# solver, eliminator, covariance parts, peak RSS GiB (the largest).
adjust_columns() {
  local wall="Elapsed (wall clock) time (h:mm:ss or m:ss)" f o="$1/adjust.out.1"
  local full_s cpu_s kb
  full_s=$(for f in "$1"/adjust.time.*; do field "$f" "$wall" | seconds; done | median)
  cpu_s=$(for f in "$1"/adjust.time.*; do
    awk -F': ' '/User time|System time/ { s += $2 } END { print s }' "$f"; done | median)
  kb=$(for f in "$1"/adjust.time.*; do field "$f" "Maximum resident set size (kbytes)"
  done | sort -g | tail -1)
  printf "%s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f" "$full_s" "$cpu_s" \
    "$(timing "$o" ' in \([0-9]*\) iterations')" \
    "$(for f in "$1"/adjust.out.*; do timing "$f" '(median \([0-9.]*\) s per'; done | median)" \
    "$(timing "$o" 'linear solver \([0-9.]*\) s')" "$(timing "$o" 'covariance \([0-9.]*\) s')" \
    "$(timing "$o" '; \([A-Z_]*\) on ')" "$(timing "$o" 'eliminator \([^ ;]*\)')" \
    "$(timing "$o" 'covariance in \([0-9]*\) part')" "$(gib "$kb")"
}
