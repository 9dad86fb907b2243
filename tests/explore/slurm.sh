#!/usr/bin/env bash
# explore --slurm against a real Slurm (issue 13): a one-node cluster started
# here (tests/sweep/slurm-cluster.sh); each generation's new designs run as a
# job array; the search through Slurm gives the local search's explore.csv,
# front.csv and sweep.csv byte for byte; a killed task is named with its log's
# last line (exit 1) and the rerun submits only the designs without a record;
# a stopped follower leaves the jobs running and the rerun follows them; the
# refusals. Not skipped when Slurm is missing: it fails (install-deps installs it).
set -uo pipefail
VP=$1
HERE=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../sweep/slurm-cluster.sh
. "$HERE/../sweep/slurm-cluster.sh"
slurm_test_begin
jsonget() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); v=eval(sys.argv[2]); print(*v) if isinstance(v, tuple) else print(v)" "$@"; }

# 24 designs, budget 12 (seed 3: 4 generations with new designs); 40 frames make a design
# last ~0.2 s, so a task (2 designs in generation 0) is alive long enough to be killed
SPACE=(--set image.width=320 --set image.height=240 --frames 40 --grid sgm.blocks=1,2,3,4 --grid pl.clock_mhz=100,150,200
       --grid ddr.read_latency_ns=100,200 --objectives fps,power --seed 3)
S=("${SPACE[@]}" --budget 12)
"$VP" explore "${S[@]}" --jobs 2 --out local 2> local.log || fail "local explore: $(tail -2 local.log)"
[ "$(wc -l < local/explore.csv)" -eq 13 ] || fail "local explore: expected 12 designs"
same_as_local() {  # DIR WHAT
    for f in explore.csv front.csv sweep.csv; do
        cmp -s "$1/$f" "local/$f" || fail "$2: $f differs from the local search: $(diff "$1/$f" "local/$f" | head -4)"
    done
}

# --- 1. the search through Slurm: the local search's files, one array per generation, progress, --json
"$VP" explore "${S[@]}" --slurm --tasks 3 --json --out s1 > s1.json 2> s1.log || fail "explore --slurm: $(tail -3 s1.log)"
same_as_local s1 "explore --slurm"
[ "$(jsonget s1.json 'd["engine"], d["evaluated"], d["ran"]')" = "slurm 12 12" ] || fail "--json: $(head -c 300 s1.json)"
subs=$(jsonget s1/slurm/jobs.json 'len(d["submissions"])')
gens=$(grep -c "new design(s) submitted as job" s1.log)
[ "$subs" -ge 2 ] && [ "$subs" = "$gens" ] || fail "expected one submission per generation with new designs: $subs in jobs.json, $gens in the log"
grep -q '^\[3/3 tasks\] generation 0 task [1-3]/3: COMPLETED' s1.log || fail "no task progress: $(head -8 s1.log)"
grep -q '^\[6/6 points\]' s1.log || fail "no point progress: $(head -8 s1.log)"
for s in $(seq "$subs"); do
    aj=$(jsonget s1/slurm/jobs.json "d['submissions'][$s-1]['array']")
    nt=$(jsonget s1/slurm/jobs.json "len(d['submissions'][$s-1]['tasks'])")
    [ "$(scontrol show job -o "$aj" | grep -c 'JobState=COMPLETED')" -eq "$nt" ] ||
        fail "array job $aj: $(scontrol show job -o "$aj" | grep -o 'JobState=[A-Z]*' | sort | uniq -c)"
    # its name says which exploration and generation it is of (issue 24)
    scontrol show job -o "$aj" | grep -q 'JobName=svp-explore-s1-g[0-9]* ' || fail "array job $aj's name: $(scontrol show job -o "$aj" | grep -o 'JobName=[^ ]*' | sort -u)"
done
# the tasks' sweeps draw no plots (the explore's own are drawn once, in s1)
ls s1/slurm/sub-*/task-*/*.png > /dev/null 2>&1 && fail "a task drew plots: $(ls s1/slurm/sub-*/task-*/*.png)"
echo "ok: 12 designs in $subs job arrays through Slurm: explore.csv, front.csv and sweep.csv identical to the local search [${SECONDS} s]"
# a rerun submits nothing (every design in the records)
"$VP" explore "${S[@]}" --slurm --tasks 3 --out s1 2> s1b.log || fail "rerun: $(tail -2 s1b.log)"
! grep -q "submitted as job" s1b.log || fail "rerun submitted designs again: $(grep submitted s1b.log)"
same_as_local s1 "rerun"

# --- 2. a task killed: named with its log's last line, exit 1; the rerun submits only what has no record
("$VP" explore "${S[@]}" --slurm --tasks 3 --out s2 2> s2.log; echo $? > s2.rc) &
follower=$!
killed=
while kill -0 $follower 2> /dev/null; do  # (no time cap: a loaded machine may take long, issue 21)
    # task 2's sweep of generation 0, once it has recorded a design (so its log has a line)
    if [ -f s2/slurm/sub-1/task-2/sweep.jsonl ] && [ "$(wc -l < s2/slurm/sub-1/task-2/sweep.jsonl)" -ge 2 ]; then
        pid=$(pgrep -f -- "--out $T/s2/slurm/sub-1/task-2" | head -1)
        [ -n "$pid" ] && kill -9 "$pid" && killed=$pid && break
    fi
    sleep 0.02
done
[ -n "$killed" ] || { kill "$follower"; fail "task 2 never ran"; }
wait "$follower"
[ "$(cat s2.rc)" = 1 ] || fail "a killed task: exit $(cat s2.rc), expected 1: $(tail -3 s2.log)"
lastline=$(grep -v '^\s*$' s2/slurm/sub-1/logs/task-2.log | tail -1)
[ -n "$lastline" ] || fail "task 2's log is empty"
grep -F "error: generation 0 task 2/3 (job " s2.log | grep -F "FAILED" > /dev/null || fail "the failed task is not named: $(tail -3 s2.log)"
grep -F "error: generation 0 task 2/3 (job " s2.log | grep -F -- "$lastline" > /dev/null ||
    fail "the log's last line ($lastline) is not in: $(grep 'error: generation' s2.log)"
kept=$(($(wc -l < s2/sweep.jsonl) - 1))
[ "$kept" -ge 5 ] || fail "the records of the tasks that completed were not kept: $kept in s2/sweep.jsonl"
echo "ok: a killed task is reported ($(grep -F 'error: generation 0 task 2/3' s2.log | cut -c1-110)...), $kept designs kept [${SECONDS} s]"
"$VP" explore "${S[@]}" --slurm --tasks 3 --out s2 2> s2b.log || fail "rerun after the failure: $(tail -3 s2b.log)"
grep -q "^explore: generation 0: 1 new design(s) submitted" s2b.log || fail "rerun did not submit only the missing design: $(grep submitted s2b.log | head -2)"
same_as_local s2 "resumed search"
echo "ok: the rerun submitted only the design without a record; same files as the local search [${SECONDS} s]"

# --- 3. the follower stopped (SIGINT): the jobs go on, the rerun follows them instead of submitting again
"$VP" explore "${S[@]}" --slurm --tasks 3 --out s3 2> s3.log &
f=$!
while kill -0 $f 2> /dev/null && [ ! -f s3/slurm/jobs.json ]; do sleep 0.05; done  # (no time cap, issue 21)
sleep 0.3
kill -INT $f
wait $f
rc=$?
[ $rc -eq 130 ] || fail "follower stopped by SIGINT: exit $rc, expected 130: $(tail -2 s3.log)"
grep -q "the jobs go on" s3.log || fail "no word on the jobs: $(tail -2 s3.log)"
"$VP" explore "${S[@]}" --slurm --tasks 3 --out s3 2> s3b.log || fail "following again: $(tail -3 s3b.log)"
# (the array may have ended before the rerun looked: then its records are taken, nothing is submitted)
grep -q "following the jobs submitted earlier for generation 0" s3b.log || ! grep -q "generation 0: .* submitted" s3b.log ||
    fail "rerun submitted generation 0 again instead of following its jobs: $(head -3 s3b.log)"
[ "$(jsonget s3/slurm/jobs.json 'sum(s["generation"] == 0 for s in d["submissions"])')" = 1 ] || fail "generation 0 submitted twice"
same_as_local s3 "followed search"
echo "ok: a stopped follower leaves the jobs running; the rerun follows them [${SECONDS} s]"

# --- 4. refusals: one line, exit 2, nothing left behind
refuse() {
    local want=$1 out=$2
    shift 2
    "$VP" explore "$@" > r.out 2> r.err
    local rc=$?
    [ $rc -eq 2 ] || fail "expected exit 2 for: $* (got $rc: $(cat r.err))"
    [ "$(wc -l < r.err)" -eq 1 ] || fail "expected one line for: $* (got: $(cat r.err))"
    grep -q -- "$want" r.err || fail "expected '$want' for: $* (got: $(cat r.err))"
    [ ! -e "$out" ] || fail "$* left $out behind"
}
refuse "go with --slurm" r1 "${S[@]}" --tasks 2 --out r1
refuse "go with --slurm" r1 "${S[@]}" --partition debug --out r1
refuse "go with --slurm" r1 "${S[@]}" --mem 1G --out r1
refuse "expected a Slurm time limit" r1 "${S[@]}" --slurm --time 10x --out r1
refuse "--tasks 0: must be 1..1000" r1 "${S[@]}" --slurm --tasks 0 --out r1
refuse "--tasks 1001" r1 "${S[@]}" --slurm --tasks 1001 --out r1
refuse "invalid partition specified: nosuch" r1 "${S[@]}" --slurm --partition nosuch --out r1
refuse "sbatch refused the options: sbatch: unrecognized option '--no-such-option'" r1 "${S[@]}" --slurm --sbatch-arg=--no-such-option --out r1
refuse "expected one sbatch option" r1 "${S[@]}" --slurm --sbatch-arg=time --out r1
PATH=/nonexistent "$VP" explore "${S[@]}" --slurm --out r1 2> r.err
[ $? -eq 2 ] && grep -q "explore --slurm: sbatch not found in PATH" r.err || fail "no sbatch: $(cat r.err)"
[ ! -e r1 ] || fail "no sbatch: r1 left behind"
echo "ok: refusals [${SECONDS} s]"
