# Sourced by the benches that scale the paper's squeeze (scale.sh, snapshot_cost.sh,
# plugin/million.sh): `widened_flask N` sets the array `widened` to the --set options of a flask
# that N elements of the 942-element table's sizes fill as 942 fill the paper's: the radius
# 25 mm x sqrt(N / 942) at the same 170 mm height, N / 942 times the solid volume (eq. 4-6 then
# identify the same sizes for any N).
widened_flask() {
  local n=$1
  widened=(--set "sand.elements=$n"
           --set "sand.solid_volume_m3=$(python3 -c "print(6.86e-5 * $n / 942)")"
           --set "flask.radius_m=$(python3 -c "import math; print(0.025 * math.sqrt($n / 942))")")
}
