# Helpers shared by scripts/scale.sh and scripts/scale-sparse.sh (sourced, not run).
field() {  # field FILE "label": the value after "label: " in /usr/bin/time -v output
  sed -n "s/^[[:space:]]*$2: //p" "$1"
}
seconds() {  # h:mm:ss or m:ss.ss -> seconds
  awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; print s }'
}
median() {
  sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
timing() {  # timing FILE REGEX: the number captured by REGEX in adjust's timing line
  sed -n "s/^timing: .*$2.*/\1/p" "$1"
}
