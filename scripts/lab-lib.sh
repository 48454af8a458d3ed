# What scripts/lab.sh and its instructor commands (lab-grade-all.sh, lab-gradescope.sh,
# lab-classroom.sh) share; sourced from the repository root.

labs() { grep -E '^lab' labs/labs.txt; }
resolve() {  # LAB -> folder name
  local want=$1
  [[ $want =~ ^[0-9]+$ ]] && want=$(printf 'lab%02d' "$want")
  local name
  name=$(labs | awk -v w="$want" '$1 == w || index($1, w "_") == 1 { print $1 }' | head -1)
  [[ -n $name ]] || { echo "lab.sh: no lab '$1' (scripts/lab.sh list)" >&2; exit 2; }
  echo "$name"
}
student_file() {  # folder -> the file the student edits
  local lab=$1 real
  real=$(labs | awk -v l="$lab" '$1 == l { print $2 }')
  if [[ -f labs/KIT ]]; then echo "$real"; else echo "labs/$lab/$(basename "$real")"; fi
}
build() {  # targets...
  # A student kit builds graders only: no test tools (and no browser) to install.
  if [[ -f labs/KIT ]]; then scripts/install-deps.sh --build-only; else scripts/install-deps.sh; fi
  cmake --preset release >/dev/null
  cmake --build --preset release -j2 --target "$@" >/dev/null
}

