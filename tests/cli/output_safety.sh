#!/usr/bin/env bash
# --out never costs the user a file: only amrtwin's own results are replaced, atomically; a signal,
# a full disk or a killed run leaves an earlier result byte-identical and no staging behind.
set -u
set -m  # job control: background runs receive SIGINT as they would from a terminal
amrtwin=$(realpath "$1") src=$(realpath "$2")
work=$(mktemp -d)
cleanup() {
  for m in "$work/disk" "$work/bdst"; do mountpoint -q "$m" 2>/dev/null && umount "$m"; done
  rm -rf "$work"
}
trap cleanup EXIT
fail=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
quick=(--backend analytic --no-pictures --no-feasibility)
scenario=$src/worlds/square_sharp_corners.yaml

# A folder's content as one fingerprint: names, types and bytes of everything in it.
fingerprint() { (cd "$1" && find . -printf '%p %y %s\n' | LC_ALL=C sort && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 cat | sha256sum); }
# A writer's leftovers (.NAME.amrtwin-TAG-PID); the file's marker (.NAME.amrtwin-result) is not one.
no_litter() { ! compgen -G "$(dirname "$1")/.$(basename "$1").amrtwin-*-*" >/dev/null; }

expect() {  # name, wanted exit status, wanted stderr part, command...
  local name=$1 want_rc=$2 want=$3
  shift 3
  "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if ((rc != want_rc)); then bad "$name: exit $rc, expected $want_rc"; cat "$work/stderr"; return 1; fi
  if ! grep -qF -- "$want" "$work/stderr"; then bad "$name: stderr lacks '$want'"; cat "$work/stderr"; return 1; fi
  return 0
}

# 1. A folder holding a foreign file: refused, the file untouched, nothing written beside it.
mkdir -p "$work/mine" && echo "my notes" >"$work/mine/notes.txt"
before=$(fingerprint "$work/mine")
expect foreign-folder 2 "a folder amrtwin did not write" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/mine" &&
  [[ $(fingerprint "$work/mine") == "$before" ]] && no_litter "$work/mine" && ok foreign-folder || bad "foreign-folder: changed"

# 2. --out . from a scratch folder: refused, its files intact (also ./ and the parent).
mkdir -p "$work/proj/sub" && echo keep >"$work/proj/keep.txt" && echo keep >"$work/proj/sub/keep.txt"
before=$(fingerprint "$work/proj")
for dest in . ./ .. sub/..; do
  (cd "$work/proj/sub" && expect "out-$dest" 2 "current folder" "$amrtwin" run "$scenario" "${quick[@]}" --out "$dest") || true
done
[[ $(fingerprint "$work/proj") == "$before" ]] && ok out-current-folder || bad "out-current-folder: changed"

# 3. A folder holding the run's inputs (scenario, URDF, motor file), a file, a link, / and home.
cp "$src/urdf/amr_skid4.urdf" "$src/urdf/motors/pololu_37d_12v_50to1.yaml" "$work/proj/"
sed -e 's#../urdf/amr_skid4.urdf#amr_skid4.urdf#' -e 's#../urdf/motors/#./#' "$scenario" >"$work/proj/base.yaml"
before=$(fingerprint "$work/proj")
expect input-folder 2 "holding the input" "$amrtwin" run "$work/proj/base.yaml" "${quick[@]}" --out "$work/proj" &&
  [[ $(fingerprint "$work/proj") == "$before" ]] && ok input-folder || bad input-folder
mkdir -p "$work/other"
sed -e "s#../urdf/amr_skid4.urdf#$work/proj/amr_skid4.urdf#" -e "s#../urdf/motors/#$src/urdf/motors/#" "$scenario" >"$work/other/s.yaml"
expect urdf-folder 2 "amr_skid4.urdf" "$amrtwin" run "$work/other/s.yaml" "${quick[@]}" --out "$work/proj" && ok urdf-folder
echo "text" >"$work/notes.txt"
expect file-as-folder 2 "an existing file" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/notes.txt" &&
  [[ $(cat "$work/notes.txt") == text ]] && ok file-as-folder || bad file-as-folder
ln -s "$work/mine" "$work/link"
expect symlink 2 "symbolic link" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/link" && ok symlink
expect root 2 "the root folder" "$amrtwin" run "$scenario" "${quick[@]}" --out / && ok root
expect home 2 "home folder" env HOME="$work/mine" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/mine" && ok home

# 4. An earlier result is replaced; one with a file the user added is not.
"$amrtwin" run "$scenario" "${quick[@]}" --variant paper --out "$work/res" >/dev/null 2>&1
test -f "$work/res/.amrtwin-result" || bad "marker missing"
"$amrtwin" run "$scenario" "${quick[@]}" --out "$work/res" >/dev/null 2>&1 && grep -q "analytic:extended" "$work/res/summary.json" &&
  no_litter "$work/res" && ok earlier-result-replaced || bad earlier-result-replaced
echo "mine" >"$work/res/added.txt"
before=$(fingerprint "$work/res")
expect result-with-foreign-file 2 "added.txt" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/res" &&
  [[ $(fingerprint "$work/res") == "$before" ]] && ok result-with-foreign-file || bad result-with-foreign-file
rm "$work/res/added.txt"
# 4b. A file amrtwin wrote that the user edited since (same name): not replaced either.
"$amrtwin" run "$scenario" "${quick[@]}" --out "$work/ed" >/dev/null 2>&1
f=$(cd "$work/ed" && find . -name summary.json | head -1)
echo "my notes" >>"$work/ed/$f"
before=$(fingerprint "$work/ed")
expect result-with-edited-file 2 "edited since" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/ed" &&
  [[ $(fingerprint "$work/ed") == "$before" ]] && ok result-with-edited-file || bad result-with-edited-file

# 5. SIGTERM and SIGINT midway: exit 143 / 130, the earlier result byte-identical, no staging left.
before=$(fingerprint "$work/res")
for sig in TERM INT; do
  "$amrtwin" run --out "$work/res" >/dev/null 2>"$work/stderr" &
  pid=$!
  sleep 2
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  want=$([[ $sig == TERM ]] && echo 143 || echo 130)
  if ((rc == want)) && grep -q "stopped by SIG$sig" "$work/stderr" && [[ $(fingerprint "$work/res") == "$before" ]] &&
    no_litter "$work/res"; then ok "sig$sig"; else bad "sig$sig: exit $rc"; cat "$work/stderr"; fi
done

# 6. SIGKILL leaves its staging; the next run into the same place removes it, and only it.
"$amrtwin" run --out "$work/res" >/dev/null 2>&1 &
pid=$!
sleep 2
kill -s KILL "$pid"
wait "$pid" 2>/dev/null
[[ $(fingerprint "$work/res") == "$before" ]] && ok sigkill-earlier-intact || bad sigkill-earlier-intact
mkdir "$work/.res.amrtwin-staging-999999999" && echo "not amrtwin's" >"$work/.res.amrtwin-staging-999999999/x"
"$amrtwin" run "$scenario" "${quick[@]}" --out "$work/res" >/dev/null 2>&1
if compgen -G "$work/.res.amrtwin-staging-$pid" >/dev/null; then bad "stale staging of $pid kept"; else ok stale-staging-removed; fi
test -f "$work/.res.amrtwin-staging-999999999/x" && ok unmarked-lookalike-kept || bad unmarked-lookalike-removed

# 6b. A run killed between its two renames left the earlier result set aside and no destination:
#     the next run puts it back before anything else (then replaces it, as asked).
mv "$work/res" "$work/.res.amrtwin-old-999999998"
expect put-back 0 "put back the earlier result" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/res" &&
  test -f "$work/res/summary.json" && no_litter "$work/res" && ok put-back-set-aside-result

# 6c. A marker of the wrong shape is not amrtwin's: a refusal, not a failure.
cp -a "$work/res" "$work/wj" && echo '{"written_by":1,"kind":"result","command":"x","entries":[]}' >"$work/wj/.amrtwin-result"
expect bad-marker 2 "a folder amrtwin did not write" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/wj" && ok bad-marker

# 7. A full disk: the earlier result stays whole. A small tmpfs where we may mount one; otherwise a
#    file-size limit makes the writes fail (EFBIG) as a full disk would (ENOSPC).
mkdir "$work/disk"
if mount -t tmpfs -o size=3m tmpfs "$work/disk" 2>/dev/null; then how=tmpfs; limit=(); else how=ulimit; limit=(1500); fi
"$amrtwin" run "$scenario" "${quick[@]}" --out "$work/disk/res" >/dev/null 2>&1 || bad "disk: first run"
before=$(fingerprint "$work/disk/res")
(
  trap '' XFSZ
  [[ ${#limit[@]} -gt 0 ]] && ulimit -f "${limit[0]}"
  exec "$amrtwin" run "$scenario" --no-feasibility --out "$work/disk/res"
) >/dev/null 2>"$work/stderr"
rc=$?
if ((rc != 0)) && [[ $(fingerprint "$work/disk/res") == "$before" ]] && no_litter "$work/disk/res"; then
  ok "full-disk ($how, exit $rc)"
else bad "full-disk ($how): exit $rc"; cat "$work/stderr"; fi

# 7b. A bind mount (same device) is a mount point too: refused before the work.
mkdir -p "$work/bsrc" "$work/bdst"
if mount --bind "$work/bsrc" "$work/bdst" 2>/dev/null; then
  expect bind-mount 2 "mount point" "$amrtwin" run "$scenario" "${quick[@]}" --out "$work/bdst" && ok bind-mount
  printf 't,v,w\n0,0,0\n0.1,0.1,0\n' >"$work/bsrc/p.csv"
  expect bind-mount-input 2 "itself" "$amrtwin" inverse "$work/bsrc/p.csv" --out "$work/bdst/p.csv" --overwrite &&
    grep -q '^t,v,w$' "$work/bsrc/p.csv" && ok inverse-input-through-bind-mount
  umount "$work/bdst"
else
  echo "skip bind-mount: this user cannot mount (the tmpfs case above used its fallback too)"
fi

# 8. inverse --out FILE: never the input profile; a foreign file only with --overwrite; its own CSV.
printf 't,v,w\n0,0,0\n0.1,0.1,0\n0.2,0.2,0.1\n' >"$work/prof.csv"
expect inverse-input 2 "the input" "$amrtwin" inverse "$work/prof.csv" --out "$work/prof.csv" --overwrite &&
  grep -q '^t,v,w$' "$work/prof.csv" && ok inverse-input
expect inverse-foreign 2 "--overwrite" "$amrtwin" inverse "$work/prof.csv" --out "$work/notes.txt" &&
  [[ $(cat "$work/notes.txt") == text ]] && ok inverse-foreign
"$amrtwin" inverse "$work/prof.csv" --out "$work/inv.csv" >/dev/null && "$amrtwin" inverse "$work/prof.csv" --out "$work/inv.csv" >/dev/null &&
  no_litter "$work/inv.csv" && ok inverse-replaces-own || bad inverse-replaces-own
# Its own CSV with a line appended since: refused, the line kept; --overwrite replaces it.
echo "appended by hand" >>"$work/inv.csv"
expect inverse-edited 2 "edited since" "$amrtwin" inverse "$work/prof.csv" --out "$work/inv.csv" &&
  [[ $(tail -n 1 "$work/inv.csv") == "appended by hand" ]] && ok inverse-edited
"$amrtwin" inverse "$work/prof.csv" --out "$work/inv.csv" --overwrite >/dev/null &&
  [[ $(tail -n 1 "$work/inv.csv") != "appended by hand" ]] && ok inverse-edited-overwrite ||
  bad inverse-edited-overwrite
# A CSV that begins as amrtwin's without its marker beside it: refused, it says why.
cp "$work/inv.csv" "$work/copied.csv"
expect inverse-no-marker 2 "no record of its content" "$amrtwin" inverse "$work/prof.csv" --out "$work/copied.csv" &&
  ok inverse-no-marker
"$amrtwin" inverse "$work/prof.csv" --out "$work/notes.txt" --overwrite >/dev/null && grep -q '^t,v,w,dv_dt' "$work/notes.txt" &&
  ok inverse-overwrite || bad inverse-overwrite
expect inverse-folder 2 "a folder" "$amrtwin" inverse "$work/prof.csv" --out "$work/mine" && ok inverse-folder
expect inverse-slash 2 "ends in '/'" "$amrtwin" inverse "$work/prof.csv" --out "$work/newf/" && test ! -e "$work/newf" &&
  ok inverse-folder-path
printf 't,v,w\n0,0,0\n0,1,0\n' >"$work/badprof.csv"
expect inverse-no-parents-left 2 "badprof.csv:3" "$amrtwin" inverse "$work/badprof.csv" --out "$work/nd1/nd2/o.csv" &&
  test ! -e "$work/nd1" && ok inverse-no-parents-left

# 9. sweep and merge-sweeps obey the same rules.
before=$(fingerprint "$work/mine")
expect sweep-foreign 2 "did not write" "$amrtwin" sweep "$scenario" --param cruise_speed --values 0.2,0.3 --backend analytic --out "$work/mine" &&
  expect merge-foreign 2 "did not write" "$amrtwin" merge-sweeps "$work/prof.csv" --out "$work/mine" &&
  [[ $(fingerprint "$work/mine") == "$before" ]] && ok sweep-and-merge-refused

# 10. A bad flag is bad input: exit 2.
expect bad-flag 2 "--bogus" "$amrtwin" run --bogus && ok bad-flag
exit $fail
