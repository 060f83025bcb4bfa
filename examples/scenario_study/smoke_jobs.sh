#!/bin/sh
# The job-list path of scenario_study as a cluster runs it, on a tiny study: write the job files,
# run jobs.txt line by line, run merge.sh, and require the tables.
# Usage: smoke_jobs.sh <scenario_study executable> <output folder>
set -e
program=$1
out=$2
rm -rf "$out"
"$program" healthy paralysis_isp --trial flexion --end 0.03 --out "$out" --write-jobs
test -x "$out/study.sbatch"
test -x "$out/run_parallel.sh"
while IFS= read -r line; do
    sh -c "$line"
done < "$out/jobs.txt"
sh "$out/merge.sh"
grep -q '^flexion,paralysis_isp,' "$out/tables/range_of_motion.csv"
grep -q '^flexion,paralysis_isp,healthy,' "$out/tables/spearman_vs_reference.csv"
grep -q '^flexion,paralysis_isp,healthy,infraspinatus,' "$out/tables/activation_difference.csv"
