# Sourced by the test scripts: `stage NAME` starts a timed stage (ending the one before) and
# `stages_report` prints every stage's wall time, so each CI log says where its minutes went.
_stage_names=()
_stage_secs=()
_stage_name=""
_stage_start=0

_stage_end() {
  if [[ -n "$_stage_name" ]]; then
    _stage_names+=("$_stage_name")
    _stage_secs+=($((SECONDS - _stage_start)))
    _stage_name=""
  fi
}

stage() {  # name
  _stage_end
  _stage_name="$1"
  _stage_start=$SECONDS
  echo "== $1"
}

stages_report() {
  _stage_end
  local i total=0
  echo "== Stage times (wall clock)"
  for i in "${!_stage_names[@]}"; do
    printf '  %-44s %4d min %02d s\n' "${_stage_names[$i]}" $((_stage_secs[i] / 60)) $((_stage_secs[i] % 60))
    total=$((total + _stage_secs[i]))
  done
  printf '  %-44s %4d min %02d s\n' "total" $((total / 60)) $((total % 60))
}
