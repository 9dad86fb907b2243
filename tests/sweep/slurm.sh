#!/usr/bin/env bash
# sweep --slurm against a real Slurm (issue 12): a one-node cluster started
# here (tests/sweep/slurm-cluster.sh), a 16-point sweep through it compared
# with the local sweep, a killed shard (named with its log's last line, merge
# not run, exit 1), the rerun submitting only that shard, following jobs after
# the follower was stopped, --slurm-script's scripts submitted as written, and
# the refusals. Not skipped when Slurm is missing: it fails (install-deps
# installs it).
set -uo pipefail
VP=$1
HERE=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=slurm-cluster.sh
. "$HERE/slurm-cluster.sh"
slurm_test_begin

# 16 points; 60 frames make a point last ~0.3 s, so a shard is alive long enough to be killed
G=(--set image.width=320 --set image.height=240 --frames 60 --grid sgm.blocks=1,2,3,4 --grid pl.clock_mhz=100,150
   --grid ddr.read_latency_ns=100,200)
"$VP" sweep "${G[@]}" --out local 2> local.log || fail "local sweep: $(tail -2 local.log)"
[ "$(wc -l < local/sweep.csv)" -eq 17 ] || fail "local sweep: expected 16 points"

# --- 1. the sweep through Slurm: same sweep.csv as the local sweep, progress, one JSON document
"$VP" sweep "${G[@]}" --slurm --tasks 4 --jobs 1 --json --out s1 > s1.json 2> s1.log || fail "sweep --slurm: $(tail -3 s1.log)"
cmp -s s1/sweep.csv local/sweep.csv || fail "Slurm sweep differs from the local one: $(diff s1/sweep.csv local/sweep.csv | head -4)"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["ok"]==16 and d["slurm"]["shards"]==4 and d["slurm"]["submitted"]==[1,2,3,4], d' s1.json ||
    fail "sweep --slurm --json: $(head -c 300 s1.json)"
grep -q "submitted 4 of 4 shard(s)" s1.log || fail "no submission line: $(head -2 s1.log)"
[ "$(grep -c '^\[[0-9]/4 shards\] shard [1-4]/4: COMPLETED' s1.log)" -eq 4 ] || fail "expected 4 shard lines: $(cat s1.log)"
grep -q '^\[16/16 points\]' s1.log || fail "no point progress: $(cat s1.log)"
for k in 1 2 3 4; do [ -s "s1/slurm/logs/shard-$k.log" ] || fail "no log of shard $k"; done
# the array and the merge ran as real Slurm jobs and ended COMPLETED
aj=$(python3 -c 'import json; print(json.load(open("s1/slurm/jobs.json"))["submissions"][-1]["array"])')
mj=$(python3 -c 'import json; print(json.load(open("s1/slurm/jobs.json"))["submissions"][-1]["merge"])')
[ "$(scontrol show job -o "$aj" | grep -c 'JobState=COMPLETED')" -eq 4 ] || fail "array job $aj: $(scontrol show job -o "$aj" | grep -o 'JobState=[A-Z]*')"
scontrol show job -o "$mj" | grep 'JobState=COMPLETED' > /dev/null || fail "merge job $mj not COMPLETED"
# the jobs' names say which sweep they are of (issue 24: every sweep's were svp-sweep / svp-merge)
[ "$(scontrol show job -o "$aj" | grep -c 'JobName=svp-sweep-s1 ')" -eq 4 ] || fail "array job's name: $(scontrol show job -o "$aj" | grep -o 'JobName=[^ ]*' | sort -u)"
scontrol show job -o "$mj" | grep -q 'JobName=svp-merge-s1 ' || fail "merge job's name: $(scontrol show job -o "$mj" | grep -o 'JobName=[^ ]*')"
# plots drawn once, by the merge: none in a shard's folder
ls s1/slurm/shard-*/*.png s1/slurm/shard-*/*.svg > /dev/null 2>&1 && fail "a shard drew plots: $(ls s1/slurm/shard-*/*.png s1/slurm/shard-*/*.svg)"
if command -v gnuplot > /dev/null; then ls s1/*.png > /dev/null 2>&1 || fail "the merge drew no plots: $(ls s1)"; fi
echo "ok: 16 points in 4 shards through Slurm: sweep.csv identical to the local sweep [${SECONDS} s]"

# rerun of a complete, merged sweep: nothing submitted, not even the merge (issue 24); --json one document
"$VP" sweep "${G[@]}" --slurm --tasks 4 --json --out s1 > s1b.json 2> s1b.log || fail "rerun: $(tail -2 s1b.log)"
grep -q "all 4 shards of s1 are complete and merged; nothing submitted" s1b.log || fail "rerun submitted jobs: $(head -2 s1b.log)"
[ "$(python3 -c 'import json; print(len(json.load(open("s1/slurm/jobs.json"))["submissions"]))')" = 1 ] || fail "rerun recorded a submission"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["ok"]==16 and d["ran"]==0 and d["slurm"]["submitted"]==[], d' s1b.json ||
    fail "rerun --json: $(head -c 300 s1b.json)"
cmp -s s1/sweep.csv local/sweep.csv || fail "rerun changed sweep.csv"
# merged records gone, shards complete: only the merge is submitted
# (sweep.json too: without sweep.jsonl it would be read as a sweep of the earlier format)
rm s1/sweep.jsonl s1/sweep.json
"$VP" sweep "${G[@]}" --slurm --tasks 4 --out s1 2> s1c.log || fail "rerun without the merged records: $(tail -2 s1c.log)"
grep -q "all 4 shards of s1 are complete; merge: job" s1c.log || fail "rerun without the merged records: $(head -2 s1c.log)"
cmp -s s1/sweep.csv local/sweep.csv || fail "re-merge changed sweep.csv"
[ -s s1/sweep.jsonl ] || fail "the re-merge wrote no records"

# --- 2. a shard killed: named with its log's last line, the merge does not run, exit 1
("$VP" sweep "${G[@]}" --slurm --tasks 4 --out s2 2> s2.log; echo $? > s2.rc) &
follower=$!
killed=
while kill -0 $follower 2> /dev/null; do  # (no time cap: a loaded machine may take long, issue 21)
    # shard 2's sweep, once it has recorded a point (so its log has a line)
    if [ -f s2/slurm/shard-2/sweep.jsonl ] && [ "$(wc -l < s2/slurm/shard-2/sweep.jsonl)" -ge 2 ]; then
        pid=$(pgrep -f -- "--shard 2/4 --out $T/s2/slurm/shard-2" | head -1)
        [ -n "$pid" ] && kill -9 "$pid" && killed=$pid && break
    fi
    sleep 0.05
done
[ -n "$killed" ] || { kill "$follower"; fail "shard 2 never ran"; }
wait "$follower"
[ "$(cat s2.rc)" = 1 ] || fail "a killed shard: exit $(cat s2.rc), expected 1: $(tail -3 s2.log)"
lastline=$(grep -v '^\s*$' s2/slurm/logs/shard-2.log | tail -1)
[ -n "$lastline" ] || fail "shard 2's log is empty"
grep -qF "error: shard 2/4 (job " s2.log || fail "the failed shard is not named: $(tail -3 s2.log)"
grep -F "error: shard 2/4 (job " s2.log | grep -F "FAILED" > /dev/null || fail "shard 2's state not FAILED: $(grep 'shard 2/4' s2.log)"
grep -F "error: shard 2/4 (job " s2.log | grep -F -- "$lastline" > /dev/null || fail "the log's last line ($lastline) is not in: $(grep 'error: shard' s2.log)"
grep -q "the merge (job [0-9]*) did not run" s2.log || fail "no word on the merge: $(tail -2 s2.log)"
[ ! -e s2/sweep.csv ] || fail "a merged sweep.csv exists although a shard failed"
mj=$(python3 -c 'import json; print(json.load(open("s2/slurm/jobs.json"))["submissions"][-1]["merge"])')
scontrol show job -o "$mj" | grep 'JobState=CANCELLED' > /dev/null || fail "merge job $mj: $(scontrol show job -o "$mj" | grep -o 'JobState=[A-Z]*')"
echo "ok: a killed shard is reported ($(grep -F 'error: shard 2/4' s2.log | cut -c1-120)...), the merge was cancelled [${SECONDS} s]"
# the rerun submits only the missing shard and completes the sweep
"$VP" sweep "${G[@]}" --slurm --tasks 4 --out s2 2> s2b.log || fail "rerun after the failure: $(tail -3 s2b.log)"
grep -q "submitted 1 of 4 shard(s)" s2b.log || fail "rerun did not submit only the failed shard: $(head -1 s2b.log)"
python3 -c 'import json; s=json.load(open("s2/slurm/jobs.json"))["submissions"]; assert s[-1]["shards"]==[2], s' || fail "jobs.json: $(cat s2/slurm/jobs.json)"
cmp -s s2/sweep.csv local/sweep.csv || fail "resumed Slurm sweep differs from the local one"
echo "ok: the rerun submitted only shard 2; sweep.csv identical to the local sweep [${SECONDS} s]"

# --- 3. the follower stopped (SIGINT): the jobs go on, a rerun follows them instead of submitting again
"$VP" sweep "${G[@]}" --slurm --tasks 4 --out s3 2> s3.log &
f=$!
while kill -0 $f 2> /dev/null && [ ! -f s3/slurm/jobs.json ]; do sleep 0.05; done  # (no time cap, issue 21)
sleep 0.5
kill -INT $f
wait $f
rc=$?
[ $rc -eq 130 ] || fail "follower stopped by SIGINT: exit $rc, expected 130: $(tail -2 s3.log)"
grep -q "the jobs go on" s3.log || fail "no word on the jobs: $(tail -2 s3.log)"
"$VP" sweep "${G[@]}" --slurm --tasks 4 --out s3 2> s3b.log || fail "following again: $(tail -3 s3b.log)"
grep -q "following the jobs submitted earlier" s3b.log || fail "rerun did not follow the queued jobs: $(head -2 s3b.log)"
[ "$(python3 -c 'import json; print(len(json.load(open("s3/slurm/jobs.json"))["submissions"]))')" = 1 ] || fail "submitted twice"
cmp -s s3/sweep.csv local/sweep.csv || fail "followed sweep differs from the local one"
echo "ok: a stopped follower leaves the jobs running; the rerun follows them [${SECONDS} s]"

# --- 4. --slurm-script: the scripts, nothing submitted; submitted as written they give the same sweep
before=$(squeue -h | wc -l)
# (--mem 1M: the test node declares no RealMemory, which Slurm takes as 1 MB)
"$VP" sweep "${G[@]}" --slurm-script --tasks 2 --partition debug --time 30 --mem 1M --sbatch-arg=--comment=svp-test --out s4 2> s4.log ||
    fail "--slurm-script: $(cat s4.log)"
[ "$(squeue -h | wc -l)" = "$before" ] || fail "--slurm-script submitted jobs"
for f in sweep.sbatch merge.sbatch submit.sh; do
    [ -x "s4/slurm/$f" ] || fail "--slurm-script: no s4/slurm/$f"
    bash -n "s4/slurm/$f" || fail "s4/slurm/$f is not valid bash"
done
for f in sweep merge; do
    grep -q '^#SBATCH --time=30$' s4/slurm/$f.sbatch || fail "--time not in $f.sbatch"
    grep -q '^#SBATCH --mem=1M$' s4/slurm/$f.sbatch || fail "--mem not in $f.sbatch"
    grep -q "^#SBATCH --job-name=svp-$f-s4$" s4/slurm/$f.sbatch || fail "job name in $f.sbatch: $(grep job-name s4/slurm/$f.sbatch)"
done
grep -q '^#SBATCH --comment=svp-test$' s4/slurm/sweep.sbatch || fail "--sbatch-arg not in the script"
grep -q '^#SBATCH --partition=debug$' s4/slurm/merge.sbatch || fail "--partition not in the script"
ids=$(bash s4/slurm/submit.sh) || fail "submit.sh: $ids"
mj=$(echo "$ids" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')
[ -n "$mj" ] || fail "submit.sh printed no merge job: $ids"
while :; do  # until the job ends (no time cap, issue 21: CTest's timeout bounds it)
    st=$(scontrol show job -o "$mj" | grep -o 'JobState=[A-Z]*' | cut -d= -f2)
    case $st in COMPLETED | FAILED | CANCELLED | TIMEOUT) break ;; esac
    sleep 0.1
done
[ "$st" = COMPLETED ] || fail "merge job of submit.sh: $st"
scontrol show job -o "$mj" | grep -q 'TimeLimit=00:30:00' || fail "--time not passed: $(scontrol show job -o "$mj" | grep -o 'TimeLimit=[^ ]*')"
cmp -s s4/sweep.csv local/sweep.csv || fail "the scripts' sweep differs from the local one"
echo "ok: --slurm-script wrote the scripts without submitting; submit.sh gave the same sweep.csv [${SECONDS} s]"

# --- 5. refusals: one line, exit 2, nothing left behind
refuse() {
    local want=$1 out=$2
    shift 2
    "$VP" sweep "$@" > r.out 2> r.err
    local rc=$?
    [ $rc -eq 2 ] || fail "expected exit 2 for: $* (got $rc: $(cat r.err))"
    [ "$(wc -l < r.err)" -eq 1 ] || fail "expected one line for: $* (got: $(cat r.err))"
    grep -q -- "$want" r.err || fail "expected '$want' for: $* (got: $(cat r.err))"
    [ ! -e "$out" ] || fail "$* left $out behind"
}
refuse "go with --slurm" r1 "${G[@]}" --tasks 2 --out r1
refuse "--tasks 17: must be 1..16" r1 "${G[@]}" --slurm --tasks 17 --out r1
refuse "--tasks 0" r1 "${G[@]}" --slurm --tasks 0 --out r1
refuse "takes no --shard" r1 "${G[@]}" --slurm --shard 1/2 --out r1
refuse "not both" r1 --slurm --merge s1 --out r1
refuse "invalid partition specified: nosuch" r1 "${G[@]}" --slurm --partition nosuch --out r1
refuse "sbatch refused the shards" r1 "${G[@]}" --slurm --sbatch-arg=--no-such-option --out r1
refuse "expected one sbatch option" r1 "${G[@]}" --slurm --sbatch-arg=time --out r1
refuse "expected a Slurm time limit" r1 "${G[@]}" --slurm --time 1h --out r1
refuse "expected a size such as 2G" r1 "${G[@]}" --slurm --mem lots --out r1
refuse "go with --slurm" r1 "${G[@]}" --time 30 --out r1
PATH=/nonexistent "$VP" sweep "${G[@]}" --slurm --out r1 2> r.err
[ $? -eq 2 ] && grep -q "sbatch not found in PATH" r.err || fail "no sbatch: $(cat r.err)"
refuse "holds this sweep in 4 shards" s1/none "${G[@]}" --slurm --tasks 2 --out s1
refuse "holds another sweep" s1/none --frames 2 --grid sgm.blocks=1,2 --slurm --out s1
echo "ok: refusals [${SECONDS} s]"
echo "ok: Slurm sweeps (${SECONDS} s) [${SECONDS} s]"
