#!/usr/bin/env bash
# The module graph from the real #include lines of src/tensegrone/<module>/ and apps/tensegrone/, and the
# check that no module includes one its wall forbids (docs/architecture.md, "Modules and their walls").
#   scripts/module-graph.sh [--root DIR]                 DOT on stdout (an edge A -> B: B includes A)
#   scripts/module-graph.sh --check [--root DIR]         exit 1 listing every include a wall forbids
#   scripts/module-graph.sh --svg FILE [--root DIR]      render with graphviz (installed from Debian if missing)
# --check also holds: the CMake DEPS of each module within its wall, quoted includes spelled
# "tensegrone/<module>/..." (a relative path would hide the module), and public headers (.hpp) including only
# the standard library and Eigen.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=dot
svg=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check) mode=check ;;
    --svg) mode=svg; svg=${2:?--svg needs a file}; shift ;;
    --root) root=${2:?--root needs a folder}; shift ;;
    *) echo "module-graph.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# The walls: the modules each module may include (docs/architecture.md keeps the same table).
declare -A wall=(
  [core]=""
  [world]="core"
  [tensegrity]="core"
  [roadmap]="core world"
  [aerial]="core world"
  [rolling]="core world tensegrity"
  [planner]="core world tensegrity roadmap aerial rolling"
  [verify]="core world tensegrity"
  [io]="core"
  [viz]="core world tensegrity io"
  [generate]="core world tensegrity verify"
  [sim]="core world tensegrity io"
  [execute]="core world tensegrity roadmap aerial rolling planner verify io sim"
  [python]="core world tensegrity roadmap aerial rolling planner verify io viz generate sim execute"
)
# Modules not written yet, drawn dashed with the edges their walls will allow; a module's line is left out
# once its folder exists (then its real includes are drawn).
planned=(
  'sim|  sim; core -> sim; world -> sim; tensegrity -> sim; io -> sim;'
  'execute|  execute; planner -> execute; sim -> execute;'
  'python|  python [label="python bindings"]; planner -> python; io -> python;'
  'maps|  maps [label="maps (inside world)"]; maps -> world;'
)
allowed() {  # module dep
  case " ${wall[$1]} " in *" $2 "*) return 0 ;; *) return 1 ;; esac
}

src="$root/src/tensegrone"
[ -d "$src" ] || { echo "module-graph.sh: no $src" >&2; exit 2; }
modules=$(find "$src" -mindepth 1 -maxdepth 1 -type d -printf '%f\n' | LC_ALL=C sort)

# "file:line:module:included" for every include of another tensegrone module, from sources in $1 owned by $2.
includes() {
  grep -rnoE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"tensegrone/[a-z_]+/' "$1" --include='*.hpp' \
    --include='*.cpp' --include='*.h' 2>/dev/null |
    sed -E "s|^([^:]+):([0-9]+):.*tensegrone/([a-z_]+)/$|\1:\2:$2:\3|" | LC_ALL=C sort -t: -k1,1 -k2,2n || true
}

edges() {  # "dep user" pairs, sorted and unique; user "cli" for the command-line tool
  for m in $modules; do includes "$src/$m" "$m"; done | awk -F: '$3 != $4 {print $4, $3}'
  [ -d "$root/apps/tensegrone" ] && includes "$root/apps/tensegrone" cli | awk -F: '{print $4, $3}'
  true
}

report() {  # "file:line:text" reason -> "file:line: reason: text"
  local f=${1%%:*} rest=${1#*:}
  echo "${f#"$root"/}:${rest%%:*}: $2: ${rest#*:}"
}

check() {
  local bad=0 f line m dep
  for m in $modules; do
    if [ -z "${wall[$m]+set}" ]; then
      echo "src/tensegrone/$m: a module with no wall: add it to docs/architecture.md and scripts/module-graph.sh"
      bad=1
    fi
  done
  while IFS=: read -r f line m dep; do
    [ -n "$f" ] && [ "$m" != "$dep" ] && [ -n "${wall[$m]+set}" ] || continue
    if ! allowed "$m" "$dep"; then
      echo "${f#"$root"/}:$line: $m includes $dep, which its wall forbids ($m may use: ${wall[$m]:-nothing})"
      bad=1
    fi
  done < <(for m in $modules; do includes "$src/$m" "$m"; done)
  # Quoted includes that do not name a module: "../x.hpp" or "x.hpp" would slip past the walls.
  while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    report "$hit" 'include a project header as "tensegrone/<module>/..."'
    bad=1
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$src" --include='*.hpp' --include='*.cpp' |
    grep -vE '#[[:space:]]*include[[:space:]]*"tensegrone/[a-z_]+/' || true)
  # Public headers: the standard library (<name>, no dot or slash) and Eigen only.
  while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    report "$hit" "a public header includes only the standard library and Eigen"
    bad=1
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<' "$src" --include='*.hpp' |
    grep -vE '#[[:space:]]*include[[:space:]]*<(Eigen/[A-Za-z]+|[a-z_0-9]+)>' || true)
  # The link dependencies CMake declares must keep to the same walls.
  if [ -f "$root/CMakeLists.txt" ]; then
    while read -r m deps; do
      for dep in $deps; do
        if [ -n "${wall[$m]+set}" ] && ! allowed "$m" "$dep"; then
          echo "CMakeLists.txt: tensegrone_module($m DEPS ... $dep): its wall forbids $dep"
          bad=1
        fi
      done
    done < <(sed -nE 's/^tensegrone_module\(([a-z_]+)[[:space:]]+DEPS[[:space:]]+([a-z_ ]+).*/\1 \2/p' \
      "$root/CMakeLists.txt" | sed -E 's/ (PRIVATE_DEPS|PUBLIC_DEPS|PRIVATE_INCLUDES).*//')
  fi
  return $bad
}

dot_graph() {
  echo "// Made by scripts/module-graph.sh from the #include lines; do not edit by hand."
  echo "digraph tensegrone {"
  echo "  rankdir=LR; node [shape=box, style=rounded, fontname=Helvetica]; edge [color=gray30];"
  echo "  // An edge A -> B: B includes A (data flows along the arrows). Dashed: not written yet."
  for m in $modules; do echo "  $m;"; done
  echo "  cli [label=\"tensegrone (CLI)\"];"
  edges | LC_ALL=C sort -u | awk '{printf "  %s -> %s;\n", $1, $2}'
  echo "  outputs [shape=note, label=\"plan.json · roadmap.json\\nview.html · SVG · CSV\"];"
  echo "  cli -> outputs;"
  echo "  node [style=\"rounded,dashed\", color=gray50, fontcolor=gray40]; edge [style=dashed, color=gray60];"
  local entry
  for entry in "${planned[@]}"; do
    [ -d "$src/${entry%%|*}" ] || echo "${entry#*|}"
  done
  echo "}"
}

case "$mode" in
  check)
    if check; then echo "module walls: every include keeps to its wall"; else exit 1; fi
    ;;
  dot) dot_graph ;;
  svg)
    if ! command -v dot >/dev/null 2>&1; then
      sudo_cmd=()
      if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
      export DEBIAN_FRONTEND=noninteractive
      "${sudo_cmd[@]}" apt-get update -qq
      "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends graphviz >/dev/null
    fi
    tmp=$(mktemp "$svg.XXXXXX")
    trap 'rm -f "$tmp"' EXIT
    # tred leaves out the edges that others imply, so the picture shows the layers; the DOT keeps every edge.
    dot_graph | tred | dot -Tsvg >"$tmp"
    chmod 644 "$tmp"
    mv "$tmp" "$svg"
    ;;
esac
