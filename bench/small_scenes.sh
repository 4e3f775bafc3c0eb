# The small scenes that together use every kind of boundary, pair term, integrator and
# diagnostic, as blastsph command-line arguments: "NAME|ARGS". Sourced by compare_runs.sh and
# restart_runs.sh; ONLY="sod1 slab" (names) keeps those alone.
cases=(
  "sod1|cases/sod_1d.toml"
  "sod2|cases/sod_2d.toml --set resolution.spacing=0.02"
  "sod1_cubic|cases/sod_1d.toml --set kernel.type=cubic_spline --set kernel.eta=1.2"
  "sod1_visc|cases/sod_1d.toml --set viscosity.switch=cullen_dehnen"
  "sod1_cond|cases/sod_1d.toml --set conductivity.switch=gradient_rate"
  "sod1_noav|cases/sod_1d.toml --set viscosity.alpha=0 --set conductivity.kappa=0 --set scene.end_time=0.05"
  "sod2_cubic_sw|cases/sod_2d.toml --set resolution.spacing=0.02 --set kernel.type=cubic_spline --set viscosity.switch=cullen_dehnen --set conductivity.switch=gradient_rate"
  "toro1|cases/stability/toro_1.toml"
  "sedov|cases/stability/sedov_2d.toml --set resolution.spacing=0.02"
  "noh|cases/stability/noh_2d.toml --set resolution.spacing=0.02"
  "mach9|cases/stability/mach9_reflection.toml"
  "water_air|cases/stability/water_air_tube.toml"
  "aq_tube|cases/materials/air_aqueous_foam_tube.toml"
  "aq_tube_paper|cases/materials/air_aqueous_foam_tube.toml --set multimass.form=paper"
  "unprot1|cases/planar/unprotected_1d.toml --set resolution.spacing=8e-3"
  "aqbar1|cases/planar/aqueous_foam_barrier_1d.toml --set resolution.spacing=8e-3"
  "unprot2|cases/planar/unprotected.toml --set resolution.spacing=1.6e-2 --set scene.end_time=6e-4"
  "aqtrap|cases/trap/aqueous_foam_trap.toml --set resolution.spacing=1.2e-2 --set scene.end_time=6e-4"
  "pstrap|cases/trap/polystyrene_foam_trap.toml --set resolution.spacing=1.2e-2 --set scene.end_time=6e-4"
  "quiet_sg|cases/trap/quiescent_trap.toml --set resolution.spacing=8e-3 --set scene.end_time=5e-4 --set stillness.from=2.5e-4 --set obstacles.treatment=skew_gradient"
  "quiet_mi|cases/trap/quiescent_trap.toml --set resolution.spacing=8e-3 --set scene.end_time=5e-4 --set stillness.from=2.5e-4"
  "trap_sg|cases/trap/shock_trap.toml --set resolution.spacing=1.2e-2 --set scene.end_time=3e-4 --set obstacles.treatment=skew_gradient"
  "oblique|cases/trap/oblique_wedge.toml --set resolution.spacing=4e-3"
  "flatwall|cases/trap/flat_wall_reflection.toml --set resolution.spacing=8e-3"
  "steady|cases/validation/steady_inflow.toml"
  "step|cases/validation/step_inflow.toml"
  "advect2|cases/validation/contact_advection_2d.toml --set resolution.spacing=0.04"
  "sembian|cases/validation/sembian_foam_tube.toml --set resolution.spacing=4e-4 --set scene.end_time=3e-4"
  "slab|cases/explosives/detonation_slab_1d.toml"
  "free_air|cases/explosives/free_air_hemisphere.toml --set resolution.spacing=2e-2 --set scene.end_time=4e-4 --set output.interval=1e-4"
)
if [ -n "${ONLY:-}" ]; then
  kept=()
  for c in "${cases[@]}"; do [[ " $ONLY " == *" ${c%%|*} "* ]] && kept+=("$c"); done
  cases=("${kept[@]}")
fi

# for_each_scene FUNCTION: calls FUNCTION NAME ARGS... for each scene, in order.
for_each_scene() {
  local c name args
  for c in "${cases[@]}"; do
    name=${c%%|*}
    read -r -a args <<< "${c#*|}"
    "$1" "$name" "${args[@]}"
  done
}
