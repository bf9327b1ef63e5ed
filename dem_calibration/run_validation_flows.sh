#!/bin/bash
# The wall-bounded DEM validation flows (Couette, then chute), one after the other, one
# engine at a time under nice.  Resumable: run it again after a stop.
#   setsid nohup bash dem_calibration/run_validation_flows.sh > runs/dem/validation_flows.log 2>&1 < /dev/null &
#   kill -TERM -- -$(cat runs/dem/validation_flows.pid)     # clean stop (chunks kept)
cd "$(dirname "$0")/.." || exit 1
mkdir -p runs/dem
echo $$ > runs/dem/validation_flows.pid
campaigns=${*:-validation_couette_mu0.5_e0.9 validation_chute_mu0.5_e0.9}
for c in $campaigns; do
    echo "=== $(date -u +%FT%TZ) $c"
    .venv/bin/mkt dem flow run "$c" --nice 10 || { rc=$?; [ $rc -eq 130 ] && exit 130; }
done
echo "=== $(date -u +%FT%TZ) all done"
