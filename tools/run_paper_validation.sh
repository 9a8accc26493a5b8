#!/usr/bin/env bash
# Runs the paper's cases for docs/validation.md, then regenerates the report from their outputs.
#
#   tools/run_paper_validation.sh RUNS_DIR [paper|reduced] [RUN ...]
#
# paper:   the case files as they are (dx = 0.0125 D, the 60 D tank): about 17 h for case A on
#          2 cores (`floecoupler check cases/paper/case_a.yaml`).
# reduced: the paper's dx (D/80) in a 21 D tank with the floe 8 D from the paddle (1.6
#          wavelengths of case A), a 5 D sponge from 16 D, a 2-period ramp for the regular waves
#          (the solitary waves, the focused groups and the beat-phase variant have tanks of their
#          own, below),
#          and a regular or solitary wave's run ended 3 sqrt(D/g) after its first fracture or
#          6 sqrt(D/g) (about a period) after its first crack through the thickness by the paper's
#          strain criterion: at D/80 the 4-row floes' pieces part long after that, if at all in
#          the run (docs/notes/validation-notebook.md, session 12). Measured in session 8: 69 ms
#          per macro step for case B (~4 h to t = 60, 2.2 h to the first full-height wave at
#          the floe); case A takes 3.3-4 h, a focused group (14.75 D tank) 2.2-2.4 h, a
#          solitary case (16 D tank) about 1.5-1.9 h (`floecoupler check`, session 11). A
#          session here is 3 h and its run folders do not survive it, so the report's archive
#          (docs/validation-runs) is what carries a run's numbers to the next session.
#          (Session 4's case A ran in an 18 D tank, its sponge 1.25 D behind the floe; the
#          sponge is now 4.25 D behind it, so that its reflection cannot shape the floe's bending.
#          Case A had not broken a bond by t = 48, so regular waves now run to t = 60.)
#          n comes from Eqs. 14-15 within the frozen-force bound (run.frozen_force_crossings):
#          without the bound case A's floe yields in still water (docs/coupling.md), at D/60 and
#          at D/80. Older digests were made with per-case caps (run.max_substeps) and the outer cone.
# RUN names (default: all): case_a case_b case_a_surface_strength case_b_surface_strength
#          case_a_no_treatment case_a_surface_strength_no_treatment case_b_no_separation
#          case_b_surface_strength_beat_phase case_b_surface_strength_second_order solitary_h015
#          solitary_h0225 solitary_h030 solitary_h030_no_separation focused_a005 focused_a0075
#          focused_a010 case_a_short case_b_short.
#          case_*_short: cases/paper/case_*_short.yaml, the wave from a relaxation zone in a 20 D
#          tank; the reduced profile leaves its tank as the file has it and sets only when it ends.
#          Variants combine: case_a_surface_strength_no_treatment is the surface reading without
#          the frozen-force treatment. A variant can branch from a kept checkpoint of its base run
#          taken before its physics mattered (docs/case-files.md, keep_checkpoints_every; docs/notes/validation-notebook.md).
# A finished run (summary.json "completed" or "stopped") is skipped; one with a checkpoint and no
# finished summary is resumed (floecoupler run --resume); delete its folder to run it again.
# FLOE_RUN_ARGS adds options to every run, e.g. FLOE_RUN_ARGS=--in-process. FLOE_REPORT=off leaves
# docs/validation.md alone (a runs folder with unfinished runs, or a test).
# Two runners side by side, each with OMP_NUM_THREADS=1, make about 1.2x the steps of one runner
# on both cores of a 2-core machine (docs/notes/validation-notebook.md, Wall time).
set -euo pipefail
{  # bash reads a { } block whole before it runs it: editing this file during a run is safe
runs=${1:?usage: tools/run_paper_validation.sh RUNS_DIR [paper|reduced] [RUN ...]}
profile=${2:-reduced}
shift $(( $# >= 2 ? 2 : 1 ))
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${FLOECOUPLER:-$here/build/release/bin/floecoupler}
[[ -x $bin ]] || { echo "run_paper_validation: $bin not built (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
case $profile in paper|reduced) ;; *) echo "run_paper_validation: profile '$profile': expected paper or reduced" >&2; exit 2;; esac
all=(case_a case_b case_b_surface_strength case_a_surface_strength solitary_h015 solitary_h030 solitary_h0225
     case_b_no_separation case_a_no_treatment case_a_surface_strength_no_treatment
     case_b_surface_strength_beat_phase solitary_h030_no_separation focused_a005 focused_a0075 focused_a010
     case_b_surface_strength_second_order case_a_short case_b_short)
(( $# > 0 )) && all=("$@")

base_case() {  # run name -> its case: case_b_no_separation, case_b_surface_strength_beat_phase -> case_b
  local base=$1 v
  for v in _no_treatment _no_separation _beat_phase _second_order _surface_strength; do base=${base/$v/}; done
  echo "$base"
}

case_file() {  # run name -> case file
  echo "$here/cases/paper/$(base_case "$1").yaml"
}

case_b_stroke2="0.001217 D" case_b_phase2=7.7  # case B's calibrated 2-omega stroke (below)
variant_sets() {  # run name -> the variant's --set arguments, one per line; variants combine
  local sets=()
  # _surface_strength: the model of the older digests, the printed outer cone with its strengths
  # read at the floe's surface (docs/ice-model.md).
  if [[ $1 == *_surface_strength* ]]; then
    sets+=(--set ice.material.flexural_strength_at=surface --set ice.material.drucker_prager=outer_cone)
  fi
  if [[ $1 == *_no_treatment ]]; then sets+=(--set run.schedule=per_substep_force); fi
  if [[ $1 == *_no_separation ]]; then sets+=(--set ice.separation=false); fi
  # _second_order (case B only): the piston's 2-omega stroke that cancels the free second
  # harmonic, calibrated in cases/validation/second_order_wave.yaml at dx = D/40 (first-order and
  # Madsen runs, tools/research.py second_harmonic_split --calibrate; docs/notes/validation-notebook.md, session 20),
  # so that the floe near the paddle sees the paper's Stokes wave without the beat.
  if [[ $1 == *_second_order* ]]; then
    sets+=(--set fluid.wavemaker.second_order=true --set "fluid.wavemaker.second_order_stroke=$case_b_stroke2"
           --set "fluid.wavemaker.second_order_phase_deg=$case_b_phase2")
  fi
  if (( ${#sets[@]} )); then printf '%s\n' "${sets[@]}"; fi
}

reduced_end() {  # run name -> the reduced profile's t_end / sqrt(D/g)
  local base
  base=$(base_case "$1")
  case $base in
    case_*) echo 60 ;;
    # Goring's crest passes x at t = start + (3.8 D / K + x) / c, K = sqrt(3H / 4D), c = sqrt(g (D + H)):
    # it leaves the floe's far end (11.75 D) at t = 26.5, 24.0 and 22.3 for H = 0.15, 0.225 and
    # 0.3 D; each run goes on 5 sqrt(D/g) beyond.
    solitary_h015) echo 32 ;;
    solitary_h0225) echo 29 ;;
    solitary_*) echo 28 ;;
    # The group focuses at t = start_time + t_focus = 5 + 33; the run goes on 6 sqrt(D/g) beyond
    # (focused_a010 parted its pieces within 1.3 of its focus, docs/notes/validation-notebook.md, session 18).
    focused_*) echo 44 ;;
    *) echo "run_paper_validation: $1: no reduced end for $base" >&2; return 1 ;;
  esac
}

reduced_run_sets() {  # run name -> the reduced profile's run.* settings: when a run ends. Given
  # again on a resume, so that a folder an older runner started ends as this runner says.
  local base end
  base=$(base_case "$1")
  end=$(reduced_end "$1")
  local sets=(--set "run.t_end=$end sqrt(D/g)")
  if [[ $base == focused_* ]]; then
    # A focused group goes on breaking the floe as it focuses and passes (Fig. 21), and Fig. 22
    # counts the pieces after that: no early stop.
    sets+=(--set "run.stop_after_fracture=0" --set "run.stop_after_crack=0")
  else
    # A regular or solitary wave breaks the floe once: the run ends 3 sqrt(D/g) after its first
    # piece boundary or 6 sqrt(D/g) after its first crack through the thickness.
    sets+=(--set "run.stop_after_fracture=3 sqrt(D/g)" --set "run.stop_after_crack=6 sqrt(D/g)")
  fi
  printf '%s\n' "${sets[@]}"
}

reduced_sets() {  # run name -> the reduced profile's --set arguments
  local base
  base=$(base_case "$1")
  local common=(--set "fluid.tank.length=21 D" --set "fluid.water.length=21 D"
                --set "ice.floe.left_edge=8 D" --set "fluid.sponge.length=5 D"
                --set "run.keep_checkpoints_every=10000")  # branch points, about 3 sqrt(D/g) apart
  if [[ $base == *_short ]]; then  # a short-tank case file is its own reduced tank: only when it ends
    common=(--set "run.keep_checkpoints_every=10000")
    mapfile -t -O "${#common[@]}" common < <(reduced_run_sets "$1")
    printf '%s\n' "${common[@]}"
    return 0
  fi
  case $base in
    case_*) common+=(--set "fluid.wavemaker.ramp_periods=2" --set "fluid.probes=[4 D, 7.5 D]") ;;
    # Nothing comes back from down-wave before a solitary run ends (reduced_run_sets), so the
    # tank ends 4.25 D behind the floe, the sponge in its last 3.5 D (24% fewer particles).
    solitary_*) common+=(--set "fluid.probes=[4 D, 7.5 D]"
                         --set "fluid.tank.length=16 D" --set "fluid.water.length=16 D"
                         --set "fluid.sponge.length=3.5 D") ;;
    # The focused groups' floe 4 D from the paddle, the focus at its middle (as in the case files)
    # at t = 33 after a 1-period ramp, the sponge from 2 D behind the floe: tools/focused_tank_geometry.py
    # puts this tank's linear group within 3.2% of A_f of the paper's 60 D tank at each point of
    # the floe from 9 before the focus to 2 after it (4.1% to 6 after; the 21 D tank of sessions
    # 16-18, floe at 8 D, focus 2 D along it at t = 41 after a 3-period ramp: 20%, its slow
    # components cut by the ramp), at 0.56 of its cost (docs/notes/validation-notebook.md, session 19).
    focused_*) common+=(--set "fluid.tank.length=14.75 D" --set "fluid.water.length=14.75 D"
                        --set "ice.floe.left_edge=4 D" --set "fluid.wavemaker.x_focus=5.875 D"
                        --set "fluid.wavemaker.t_focus=33 sqrt(D/g)" --set "fluid.wavemaker.ramp_periods=1"
                        --set "fluid.probes=[2 D, 5.875 D]") ;;
  esac
  mapfile -t -O "${#common[@]}" common < <(reduced_run_sets "$1")
  # _beat_phase (case B only): the floe at the paper's steady phase of the beat between the bound
  # and the free second harmonic (2 pi / (k_2 - 2 k) = 6.56 D): the paper's 29 D is 4.42 beats
  # from the paddle, 2.75 D is 0.42. The free harmonic travels at c_g = 0.30 sqrt(g D), so it is
  # fully there when this floe breaks, and the paper's floe never sees it before its t_end; the
  # run asks how far the break moves with it, not what the paper's floe saw. Near the paddle it
  # fits a session: the sponge from 4 D behind the floe (6 D for r9), the tank ending 9 D behind
  # it (65% of the reduced tank's water), the probes 1.25 D and more from the paddle, where the
  # piston's first evanescent mode (k_1 D = 2.9) has fallen below 3%. The floe reflects 0.7% of
  # case B's wave, 60% of the free harmonic (docs/notes/validation-notebook.md, session 19).
  # _second_order runs in the same tank, so that only the free harmonic differs from _beat_phase's.
  if [[ $1 == *_beat_phase* || $1 == *_second_order* ]]; then
    common+=(--set "ice.floe.left_edge=2.75 D" --set "fluid.tank.length=13.75 D" --set "fluid.water.length=13.75 D"
             --set "fluid.probes=[1.25 D, 2.25 D]")
  fi
  printf '%s\n' "${common[@]}"
}

floe_moved() {  # run name -> a message when RUNS/NAME, started with the reduced profile, has its
  # floe elsewhere than the profile puts it now (a folder from before session 19's tanks), else nothing
  local out=$runs/$1 edge had
  [[ -d $out && $(cat "$runs/$1.profile" 2>/dev/null || true) == reduced ]] || return 0
  if [[ ! -r $out/case.yaml ]]; then
    echo "$out has no case.yaml; expected the folder of a run the runner started: delete it to run $1 again"
    return 0
  fi
  edge=$(reduced_sets "$1" | sed -n 's/^ice\.floe\.left_edge=//p' | tail -n 1)
  [[ -n $edge ]] || return 0  # a short-tank case keeps its own floe
  had=$(sed -n 's/^ *left_edge: *\([^#]*[^# ]\) *\(#.*\)\?$/\1/p' "$out/case.yaml" | head -n 1)
  if [[ $had != "$edge" ]]; then
    echo "$out has its floe at ${had:-?}; the reduced profile puts it at $edge now: delete the folder to run it again (its digest stays in docs/validation-runs)"
  fi
}

# Every name is checked before anything runs (reduced_sets runs in a subshell: an exit there
# would not stop the runner).
for name in "${all[@]}"; do
  [[ -f $(case_file "$name") ]] || { echo "run_paper_validation: $name: no case file $(case_file "$name")" >&2; exit 2; }
  if [[ $name == *_beat_phase* && $(base_case "$name") != case_b ]]; then
    echo "run_paper_validation: $name: _beat_phase is worked out for case_b only" >&2; exit 2
  fi
  if [[ $name == *_second_order* && $(base_case "$name") != case_b ]]; then
    echo "run_paper_validation: $name: _second_order's stroke is calibrated for case_b's wave only" >&2; exit 2
  fi
  if [[ $name == *_second_order* && $name == *_beat_phase* ]]; then
    echo "run_paper_validation: $name: _second_order and _beat_phase share a tank and differ in the free harmonic; expected one of them" >&2; exit 2
  fi
  if [[ $profile == reduced ]]; then
    moved=$(floe_moved "$name")
    [[ -z $moved ]] || { echo "run_paper_validation: $moved" >&2; exit 2; }
  fi
done
mkdir -p "$runs"

for name in "${all[@]}"; do
  out=$runs/$name
  # RUNS/NAME.profile: the profile a folder was started with. A resume keeps to it; a folder
  # from before the file existed is resumed as it is.
  started=$(cat "$runs/$name.profile" 2>/dev/null || true)
  if [[ -n $started && $started != "$profile" ]]; then
    echo "run_paper_validation: $out was started with the $started profile; run it with $started" >&2
    exit 2
  fi
  focused=0; [[ $(base_case "$name") == focused_* ]] && focused=1
  if [[ -f $out/summary.json ]] && grep -q '"status": "\(completed\|stopped\)"' "$out/summary.json"; then
    # A reduced focused run short of its end is not done: an older runner ended them after the
    # first fracture, or at t = 51, 5 sqrt(D/g) after the focus.
    t_end=$(grep -o '"t_end_nd": [0-9.]*' "$out/summary.json" | grep -o '[0-9.]*$' || echo 0)
    if (( focused )) && [[ $started == reduced ]] &&
       awk -v t="$t_end" -v end="$(reduced_end "$name")" 'BEGIN { exit !(t < end - 0.01) }'; then
      echo "run_paper_validation: $name ended early (t = $t_end sqrt(D/g)); resumed to its end"
    else
      echo "run_paper_validation: $name done, skipped"
      continue
    fi
  fi
  read -r -a user_args <<< "${FLOE_RUN_ARGS:-}"
  mapfile -t extra < <(variant_sets "$name")
  if [[ -d $out/checkpoint ]] && compgen -G "$out/checkpoint/step_*" > /dev/null; then
    echo "run_paper_validation: $name resumed from $out"
    # The variant's sets again: a variant folder may start from another run's checkpoint taken
    # before the variant's physics mattered (docs/notes/validation-notebook.md, session 9). A reduced
    # folder gets its profile's end settings again; FLOE_RUN_ARGS come last and win.
    cmd=("$bin" run --resume "$out" --no-progress "${extra[@]}")
    if [[ $started == reduced ]]; then mapfile -t -O "${#cmd[@]}" cmd < <(reduced_run_sets "$name"); fi
    [[ -n $started ]] || echo "run_paper_validation: no $runs/$name.profile; $out resumed with its own settings"
    cmd+=("${user_args[@]}")
  else
    rm -rf "$out" "$runs/$name.legs" "$runs/$name.started"
    args=()
    if [[ $profile == reduced ]]; then mapfile -t args < <(reduced_sets "$name"); fi
    echo "run_paper_validation: $name ($profile) -> $out"
    echo "$profile" > "$runs/$name.profile"
    date -u +%Y-%m-%dT%H:%M:%SZ > "$runs/$name.started"  # which of two tanks' runs is the newer (the report)
    cmd=("$bin" run "$(case_file "$name")" --out "$out" --no-progress "${args[@]}" "${extra[@]}" "${user_args[@]}")
  fi
  start=$(date +%s)
  rc=0
  "${cmd[@]}" >> "$runs/$name.log" 2>&1 || rc=$?
  echo $(( $(date +%s) - start )) >> "$runs/$name.legs"  # wall seconds of this leg, for the report
  if (( rc == 130 || rc == 143 )); then  # SIGINT / SIGTERM: the run checkpointed where it was
    echo "run_paper_validation: $name interrupted after $(( $(date +%s) - start )) s, checkpoint kept; run the same command to resume it" >&2
  elif (( rc != 0 )); then
    echo "run_paper_validation: $name failed after $(( $(date +%s) - start )) s; see $runs/$name.log" >&2
  fi
done
if [[ ${FLOE_REPORT:-on} == @(off|0|no) ]]; then
  echo "run_paper_validation: FLOE_REPORT=off, docs/validation.md not regenerated"
else
  /usr/bin/python3 "$here/tools/validation_report.py" "$runs" --archive "$here/docs/validation-runs" \
    --out "$here/docs/validation.md"
fi
exit 0
}
