#!/usr/bin/env bash
# Plugin files and folders as a hostile or unlucky user leaves them (issue 10: defect 6, the
# security section, and defect 11's plugin cases), and `design`'s tracker capability:
#   - a truncated library and a text file beside good plugins: `plugins` lists the good ones and
#     each bad file with its reason; `validate` with another plugin works; choosing the bad one
#     fails with exit 2 and the reason (never a crash inside dlopen);
#   - a plugin folder without search permission: skipped with a warning, the plugin found later
#     is used (run as an unprivileged user when the test runs as root);
#   - plugin names outside [a-z0-9_] and a plugin declaring a negative state size: exit 2, located;
#   - the resolved config names the file each plugin was loaded from;
#   - `design --q inf|nan|-1|0`: exit 2 with the option named; `design` lists every tracker
#     declaring the outer-law capability (kanayama, vfo) and none of the others.
# Args: NTRAILER SOURCE_DIR FIXTURE_DIR
set -uo pipefail
bin=$1; src=$2; fixtures=$3
tmp=$(mktemp -d); trap 'chmod -R u+rwx "$tmp"; rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
cfg="$src/configs/paper/sim2.yaml"
plugins=$(dirname "$("$bin" plugins | grep -m1 'file: .*libntrailer_tracker_vfo.so' | sed 's/^ *file: //')")
pass=0; fail=0
ok() { echo "ok: $1"; pass=$((pass + 1)); }
bad() { echo "FAIL: $1"; fail=$((fail + 1)); }
# expect NAME STATUS PATTERN -- COMMAND...: exit STATUS and PATTERN (grep -E) in stdout+stderr
expect() {
  local name=$1 status=$2 pattern=$3; shift 4
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [[ $rc -ne $status ]]; then bad "$name: exit $rc, expected $status"; echo "$out" | tail -5; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then bad "$name: no /$pattern/ in"; echo "$out" | tail -5; return; fi
  ok "$name"
}

# --- bad files beside good ones -----------------------------------------------------------------
mkdir "$tmp/bad"
size=$(stat -c %s "$plugins/libntrailer_tracker_vfo.so")
head -c $((size / 2)) "$plugins/libntrailer_tracker_vfo.so" > "$tmp/bad/libntrailer_tracker_half.so"
echo "not a library" > "$tmp/bad/libntrailer_tracker_text.so"
cp "$plugins/libntrailer_tracker_kanayama.so" "$tmp/bad/libntrailer_tracker_kanayama.so"
expect "plugins lists the good plugins" 0 "^tracker kanayama 1.0.0" -- "$bin" plugins --plugin-path "$tmp/bad"
expect "plugins lists the built-in ones too" 0 "^estimator levant " -- "$bin" plugins --plugin-path "$tmp/bad"
expect "plugins reports the truncated file" 0 "libntrailer_tracker_half.so: cannot load plugin .*truncated" -- \
  "$bin" plugins --plugin-path "$tmp/bad"
expect "plugins reports the text file" 0 "libntrailer_tracker_text.so: .*not an ELF file" -- \
  "$bin" plugins --plugin-path "$tmp/bad"
expect "validate with a good plugin beside bad files" 0 "valid \([0-9]+ trailers, tracker kanayama\)" -- \
  "$bin" validate "$cfg" --plugin-path "$tmp/bad" --set 'controller.tracker={plugin: kanayama}'
expect "choosing the truncated plugin: exit 2, the reason" 2 "controller.tracker.plugin: cannot load plugin .*truncated" -- \
  "$bin" validate "$cfg" --plugin-path "$tmp/bad" --set 'controller.tracker={plugin: half}'

# --- the resolved config names each plugin's file ---------------------------------------------------
expect "resolved config names the plugin file" 0 "# $tmp/bad/libntrailer_tracker_kanayama.so" -- \
  "$bin" validate "$cfg" --plugin-path "$tmp/bad" --set 'controller.tracker={plugin: kanayama}'

# --- a folder without search permission -----------------------------------------------------------
mkdir "$tmp/locked" "$tmp/later"
cp "$plugins/libntrailer_tracker_kanayama.so" "$tmp/later/"
chmod 000 "$tmp/locked"
as_user=()
[[ $(id -u) -eq 0 ]] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
expect "unsearchable folder: warning, later folder used" 0 "warning: skipped plugin folder $tmp/locked: Permission denied" -- \
  "${as_user[@]}" "$bin" validate "$cfg" --plugin-path "$tmp/locked" --plugin-path "$tmp/later" \
  --set 'controller.tracker={plugin: kanayama}'
expect "unsearchable folder: the plugin of the later folder" 0 "# $tmp/later/libntrailer_tracker_kanayama.so" -- \
  "${as_user[@]}" "$bin" validate "$cfg" --plugin-path "$tmp/locked" --plugin-path "$tmp/later" \
  --set 'controller.tracker={plugin: kanayama}'
expect "unsearchable folder: plugins reports it" 0 "$tmp/locked: cannot (search|list)" -- \
  "${as_user[@]}" "$bin" plugins --plugin-path "$tmp/locked"

# --- plugin names and sizes -----------------------------------------------------------------------
for name in '../../tmp/evil' 'Vfo' '/abs/x' 'a-b'; do
  expect "plugin name '$name' refused" 2 "controller.tracker.plugin: tracker plugin name '$name': a plugin name is non-empty and of \[a-z0-9_\]" -- \
    "$bin" validate "$cfg" --set "controller.tracker={plugin: '$name'}"
done
expect "negative state size: exit 2" 2 "controller: tracker 'negative_state' declares state_size -1" -- \
  "$bin" validate "$cfg" --plugin-path "$fixtures" --set 'controller.tracker={plugin: negative_state}'
expect "negative memory size: exit 2" 2 "memory_size -3: sizes must be >= 0" -- \
  "$bin" validate "$cfg" --plugin-path "$fixtures" --set 'controller.tracker={plugin: negative_state, params: {memory: true}}'

# --- design -----------------------------------------------------------------------------------------
n10="$src/configs/scale/n10.yaml"
for q in inf nan -1 0 -inf; do
  expect "design --q $q: exit 2" 2 "^error: --q $q: must be a finite number > 0" -- "$bin" design "$n10" "--q=$q"
done
expect "design --r inf: exit 2" 2 "^error: --r inf: must be a finite number > 0" -- "$bin" design "$n10" --r inf
out=$("$bin" design "$n10" --q 100 2>&1)
if [[ $(grep -cE '^  [a-z_]+( \(|: not realisable)' <<<"$out") -eq 2 ]] && grep -q '^  kanayama (' <<<"$out" &&
   grep -q '^  vfo: not realisable' <<<"$out"; then ok "design lists exactly the trackers with the capability"
else bad "design's list of trackers"; echo "$out"; fi
expect "design --tracker chooses the check's tracker" 2 "--tracker vfo: no tracker plugin of that name" -- \
  "$bin" design "$n10" --q 100 --tracker vfo
expect "design --tracker kanayama" 0 "controller.tracker=\{plugin: kanayama, params: \{k_x: 1, k_y: " -- \
  "$bin" design "$n10" --q 100 --tracker kanayama

echo "plugin files: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
