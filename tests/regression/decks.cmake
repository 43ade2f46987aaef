# Deck-level tests: the executable on the shipped decks, as a user runs them.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(SPHLUA_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py)
set(RODS ${PROJECT_SOURCE_DIR}/decks/rods.lua)
set(ROUT ${CMAKE_BINARY_DIR}/test-out)

# A deck run whose summary later checks read (a fixture of the same name),
# and a check of summaries with check_summary.py (needs those fixtures).
function(sphlua_deck_run name fixture)
  add_test(NAME "${name}" COMMAND sphlua ${ARGN} --out ${ROUT}/${fixture})
  set_tests_properties("${name}" PROPERTIES FIXTURES_SETUP ${fixture})
endfunction()
function(sphlua_deck_check name fixtures)
  add_test(NAME "${name}" COMMAND ${SPHLUA_CHECK} ${ARGN})
  set_tests_properties("${name}" PROPERTIES FIXTURES_REQUIRED "${fixtures}")
endfunction()

# P1 at 200 particles per rod, AV alpha = beta = 1: the issue's thresholds.
sphlua_deck_run("deck: rods with AV alone" rods_av ${RODS} correction=off)
sphlua_deck_run("deck: rods with the Shaw-Reid correction" rods_sr ${RODS})
sphlua_deck_run("deck: rods without AV" rods_noav ${RODS} av=false)

sphlua_deck_check("deck: rods correction recovers the kinetic energy AV loses" "rods_av;rods_sr"
  AV=${ROUT}/rods_av/summary.json SR=${ROUT}/rods_sr/summary.json
    "SR.ke_recovery >= 0.95"
    "1 - SR.ke_recovery <= 0.5 * (1 - AV.ke_recovery)"
    "AV.ke_recovery < 0.97"
    "abs(SR.contact_time_err) < 0.03"
    "SR.rebound_velocity_err < 0.02"
    "SR.particles == 400")

sphlua_deck_check("deck: rods without AV conserve energy and rebound" "rods_noav"
  N=${ROUT}/rods_noav/summary.json
    "N.energy_drift_max < 2e-4" "N.ke_recovery > 0.97" "abs(N.contact_time_err) < 0.03")

# --dry-run lists the pipeline; with AV off there is no AV term and no correction pass.
add_test(NAME "deck: rods --dry-run lists AV and correction passes" COMMAND sphlua ${RODS} --dry-run --out ${ROUT}/dry)
set_tests_properties("deck: rods --dry-run lists AV and correction passes" PROPERTIES
  PASS_REGULAR_EXPRESSION "Monaghan AV.*\n(.*\n)*.*\\] correction: Shaw-Reid")
# The correction's shock limiter is on by default: its pass after the EOS, the
# correction smoothing the limited field; limiter=none lists neither.
add_test(NAME "deck: rods --dry-run lists the correction's shock limiter" COMMAND sphlua ${RODS} --dry-run --out ${ROUT}/dry_lim)
set_tests_properties("deck: rods --dry-run lists the correction's shock limiter" PROPERTIES
  PASS_REGULAR_EXPRESSION "correction: shaw-reid, form paper, lambda 1, limiter shock \\(shock_xi 0.1\\)\n(.*\n)*.*\\] correction_limiter: .*\n(.*\n)*.*\\] correction: Shaw-Reid.*of the AV away from shocks")
add_test(NAME "deck: rods --dry-run with limiter=none lists no limiter"
  COMMAND sphlua ${RODS} limiter=none --dry-run --out ${ROUT}/dry_nolim)
set_tests_properties("deck: rods --dry-run with limiter=none lists no limiter" PROPERTIES
  FAIL_REGULAR_EXPRESSION "correction_limiter;away from shocks;shock_f" PASS_REGULAR_EXPRESSION "limiter none.*moves shocks")
add_test(NAME "deck: rods --dry-run with AV off lists no AV or correction pass"
  COMMAND sphlua ${RODS} av=false --dry-run --out ${ROUT}/dry_noav)
set_tests_properties("deck: rods --dry-run with AV off lists no AV or correction pass" PROPERTIES
  FAIL_REGULAR_EXPRESSION "Monaghan AV;\\] correction;a_av" PASS_REGULAR_EXPRESSION "\\] momentum")

# A misspelt option is refused with its name and the deck line.
add_test(NAME "deck: misspelt option names the option and the line"
  COMMAND sphlua ${PROJECT_SOURCE_DIR}/decks/errors/misspelt_option.lua --out ${ROUT}/err)
set_tests_properties("deck: misspelt option names the option and the line" PROPERTIES
  WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "misspelt_option.lua:[0-9]+:.*alpah")

# P2, coarse (dx = 4 mm, 1.2 periods): the plate swings with the first-mode
# amplitude v_tip / omega = 0.1154 m and a period closer to the thin plate's
# 0.2541 s than PySPH's on the same input at twice the resolution (+14 % at
# dx = 2 mm, tools/pysph; measured +12.3 % here, +8.7 % at dx = 2 mm: the
# accuracy study's P2 rows). A plate whose tensile fibres fail hinges at the
# root and never swings back, so no period is measured at all.
set(PLATE ${PROJECT_SOURCE_DIR}/decks/plate.lua)
sphlua_deck_run("deck: plate (coarse) swings with the thin-plate period" plate ${PLATE} dx=0.004 periods=1.2 snapshots=2)
sphlua_deck_check("deck: plate period closer than PySPH's at dx 2 mm, and amplitude" "plate"
  P=${ROUT}/plate/summary.json
    "P.periods_measured >= 1" "abs(P.period_err) < 0.14" "abs(P.amplitude_first_m / 0.1154 - 1) < 0.05")

# The same with the kernel-gradient correction of the velocity gradient: the
# period error drops from +12.3 % to +3.1 % (and at dx = 2 mm from +8.7 % to
# +3.6 %, docs/validation.md P2): the plate's bending lives in its surface fibres, where the
# plain SPH gradient misses part of the strain rate.
sphlua_deck_run("deck: plate (coarse) with the gradient correction" plate_gc ${PLATE} dx=0.004 periods=1.2 snapshots=2 gradient_correction=true)
sphlua_deck_check("deck: plate gradient correction brings the period within 5 %" "plate;plate_gc"
  P=${ROUT}/plate/summary.json G=${ROUT}/plate_gc/summary.json
    "G.periods_measured >= 1" "abs(G.period_err) < 0.05" "G.period_err < P.period_err - 0.05")

# P2's accurate recipe at dx = 2 mm: the gradient correction plus a rigid
# clamp (clamp=fixed holds the root L/4 instead of leaving it free between the
# fixed layers, where it rotates through its kernel coupling: +4 % of period).
# Measured -0.7 % (2.2 periods) and -0.67 % (1.1); at dx = 1 mm +2.4 %
# (docs/validation.md P2). With either ingredient alone the error is +3.6 % / +4.5 %, so
# the 3 % bound tells them apart. (At dx = 4 mm the rigid root's corner
# hinges the plate: use clamp=fixed at dx <= 2 mm.)
sphlua_deck_run("deck: plate, gradient correction and rigid clamp (dx 2 mm)" plate_gcf ${PLATE} dx=0.002 periods=1.1 snapshots=1 gradient_correction=true clamp=fixed)
sphlua_deck_check("deck: plate period within 3 % at dx 2 mm" "plate_gcf"
  G=${ROUT}/plate_gcf/summary.json
    "G.periods_measured >= 1" "abs(G.period_err) < 0.03" "abs(G.amplitude_first_m / 0.1154 - 1) < 0.1")

# P2's amplitude criterion (closer to 1 with the correction than with AV
# alone), at dx = 4 mm with the gradient correction, 2.5 periods: AV alone
# keeps 0.980 of the first swing, AV + the conservative correction 0.985 (a
# quarter less loss); the paper's form keeps 0.954 (its energy error, as on
# the rings below), so the bound tells the forms apart. Without the gradient
# correction the plate is too soft and no form helps (0.853 AV alone, 0.849
# conservative, 0.751 paper: docs/validation.md P2).
foreach(c off conservative)
  if(c STREQUAL "off")
    set(corr correction=off)
  else()
    set(corr correction=shaw-reid form=conservative)
  endif()
  sphlua_deck_run("deck: plate (coarse, gradient correction), correction ${c}" plate_amp_${c}
    ${PLATE} dx=0.004 snapshots=1 gradient_correction=true ${corr})
endforeach()
sphlua_deck_check("deck: plate keeps more amplitude with the conservative correction than with AV alone"
  "plate_amp_off;plate_amp_conservative"
  A=${ROUT}/plate_amp_off/summary.json C=${ROUT}/plate_amp_conservative/summary.json
    "A.amplitude_decay_periods >= 2.5" "C.amplitude_decay_periods >= 2.5"
    "1 - C.amplitude_decay < 0.85 * (1 - A.amplitude_decay)" "abs(C.period_err) < 0.05")

# P3, coarse (dx = 1 mm), the benchmark's artificial stress eps = 0.3, to
# 4e-4 s: the rings bounce, separate (measured at 300 us; PySPH 301 us) and
# stay whole (no particle more than 2 dx from its ring, and no crack through
# a ring's wall: hoop gap, measured 1.42 dx in both rings); without artificial
# stress the same check must see them break up. Before the contact cut
# tensile receding pairs one by one (continuity_pass.hpp), two particles at
# the contact patch's edges stayed glued to the other ring during the rebound
# (torn off at 292 us) and the rings separated only at 410 us. Before the
# deck drew its circles clear of the lattice points (decks/rings.lua), the
# left ring had a one-particle pit in its inner surface at its back, where
# the bending puts that surface in hoop tension: it cracked there from
# 150 us and opened into a C (hoop gap 38 dx at 4e-4 s, the right ring
# 1.4 dx) while the detached count stayed 0, and the rings separated at 337 us.
set(RINGS ${PROJECT_SOURCE_DIR}/decks/rings.lua)
sphlua_deck_run("deck: rings with artificial stress" rings_as ${RINGS} dx=0.001 t_end=4e-4 snapshots=1)
sphlua_deck_run("deck: rings without artificial stress" rings_noas ${RINGS} dx=0.001 t_end=2.5e-4 snapshots=2 artificial_stress=0)
sphlua_deck_check("deck: rings stay whole only with artificial stress" "rings_as;rings_noas"
  AS=${ROUT}/rings_as/summary.json NO=${ROUT}/rings_noas/summary.json
    "AS.stable == 1" "AS.max_detached_particles == 0" "NO.stable == 0" "NO.max_detached_particles > 100"
    "abs(AS.ke_initial / 124.5 - 1) < 0.01" "AS.mirror_unmatched_particles == 0"
    "AS.max_hoop_gap_left_dx < 2" "AS.max_hoop_gap_right_dx < 2")
sphlua_deck_check("deck: rings separate after the bounce, whole" "rings_as"
  S=${ROUT}/rings_as/summary.json
    "S.separated == 1" "abs(S.separation_time_s / 3.01e-4 - 1) < 0.05" "S.max_detached_particles == 0"
    "abs(S.ke_at_separation / 0.703 - 1) < 0.1" "0.6 < S.ke_recovery < 0.8" "S.energy_drift_max < 1e-4" "S.max_cut_pairs_in_contact > 0")

# Two rubber discs striking head on (tests/regression/scenes/discs_contact.lua,
# 2 x 316 particles, the rings' artificial stress and XSPH): across the
# interface only the compressive part of a pair's stress force along the
# interface normal acts, so the force between the discs never pulls (pull_over_push 0; 1.5e-3
# when the pairs across carried their whole stress force, the tension and
# shear that dragged 13 particles off the rings at dx 0.5 mm), and they part
# whole with momentum to round-off.
sphlua_deck_run("deck: discs in compression-only contact" discs_contact
  ${CMAKE_CURRENT_LIST_DIR}/scenes/discs_contact.lua)
sphlua_deck_check("deck: discs in contact push and never pull, and part whole" "discs_contact"
  D=${ROUT}/discs_contact/summary.json
    "D.pull_over_push == 0" "D.max_detached_particles == 0" "D.separated == 1"
    "D.momentum_drift_max < 1e-12" "D.energy_drift_max < 3e-4")

# P5, coarse (dx = 0.8 mm, 2,080 particles, ~3,000 steps): the copper bar
# comes to rest with a final length within 5 % of the literature's 21.4 mm
# (measured 20.99 mm here; 21.03 mm at dx = 0.4 mm, docs/validation.md P5).
set(TAYLOR3D ${PROJECT_SOURCE_DIR}/decks/taylor3d.lua)
sphlua_deck_run("deck: taylor3d (coarse) runs to rest" taylor3d ${TAYLOR3D} dx=0.0008 snapshots=1)
sphlua_deck_check("deck: taylor3d final length within 5 % of 21.4 mm" "taylor3d"
  T=${ROUT}/taylor3d/summary.json
    "abs(T.final_length_mm / 21.4 - 1) < 0.05" "T.ke_fraction_final < 0.01" "T.max_eps_p > 1")

# P7, coarse (dx = 0.4 mm, 1,090 particles): stable to the end at 3.1 and at
# 6 km/s by the benchmark's criteria; without AV the same input fails, and
# the run stops with a diagnosis instead of producing numbers.
set(HVI ${PROJECT_SOURCE_DIR}/decks/hvi.lua)
foreach(v 3100 6000)
  sphlua_deck_run("deck: hvi at ${v} m/s" hvi_${v} ${HVI} dx=0.0004 v0=${v} snapshots=1)
  sphlua_deck_check("deck: hvi at ${v} m/s is stable" hvi_${v}
    H=${ROUT}/hvi_${v}/summary.json
      "H.stable == 1" "H.max_speed_ratio < 2" "H.dt_ratio_min > 1e-3" "H.energy_drift_max < 0.05"
      "H.t_final >= 8e-6 * (1 - 1e-9)" "H.perforated == 1")
endforeach()
add_test(NAME "deck: hvi without AV stops with a diagnosis (exit 3)"
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/expect_exit.sh 3
    "numerical failure at step [0-9]+.*particle [0-9]+ of body '(projectile|plate)': field '[a-z_]+'"
    $<TARGET_FILE:sphlua> ${HVI} dx=0.0004 av=false snapshots=1 --out ${ROUT}/hvi_noav)

# Conservative correction on the rings (two bodies, contact, artificial
# stress, XSPH; dx = 2 mm, 1.5e-4 s): momentum to round-off and total energy
# to the integrator's accuracy (measured 8e-5); the paper's form on the same
# run drifts 13 % in energy and 8e-4 in momentum, so the check can tell them
# apart. The left ring spins (spin=0.5): in the head-on, mirror-symmetric
# collision the two rings' momentum errors cancel exactly (the paper's form
# measured 5e-16 there), and the check could not fail.
foreach(form conservative paper)
  sphlua_deck_run("deck: rings, correction form ${form}" rings_${form}
    ${RINGS} dx=0.002 t_end=1.5e-4 correction=shaw-reid form=${form} spin=0.5 snapshots=1)
endforeach()
sphlua_deck_check("deck: rings, conservative correction keeps momentum and energy" "rings_conservative;rings_paper"
  C=${ROUT}/rings_conservative/summary.json P=${ROUT}/rings_paper/summary.json
    "C.momentum_drift_max < 1e-12" "C.energy_drift_max < 2e-4" "P.energy_drift_max > 10 * C.energy_drift_max"
    "P.momentum_drift_max > 1e-6")

# P4 at the default (PySPH's) resolution, dx = 0.385 mm, hdx = 2, AV +
# correction: the bar comes to rest, and its final length and face width lie
# in a band from the convergence study (docs/validation.md P4: L/L0 0.828,
# 0.817, 0.812, 0.810 and face/W0 2.10, 2.27, 2.34, 2.35 at dx = 0.77, 0.385,
# 0.19, 0.096 mm; Richardson's estimate of the limit L/L0 = 0.809, face/W0
# 2.35). AV alone gives 0.853 and 1.93 here (more of the kinetic energy heats
# instead of deforming), outside the band; PySPH on the same input does not
# come to rest (it springs back off the wall).
set(TAYLOR2D ${PROJECT_SOURCE_DIR}/decks/taylor2d.lua)
sphlua_deck_run("deck: taylor2d comes to rest" taylor2d ${TAYLOR2D} snapshots=1)
sphlua_deck_check("deck: taylor2d final shape inside the convergence band" "taylor2d"
  T=${ROUT}/taylor2d/summary.json
    "T.ke_fraction_final < 0.01" "0.80 <= T.final_length <= 0.83" "2.15 <= T.face_width <= 2.45")

# The lattice's orientation: the bar filled on a square lattice turned by 30
# degrees and on a hexagonal one turned by 45 ends within 1 % of the
# unrotated square lattice's length and 3 % of its face width (measured at
# this dx: 0.16 % and 0.59 %, 0.46 % and 1.60 %; results/lattice_rotation/).
# With hdx = 1.3 the square lattice tears along its columns under the face
# and the face differs by 8-10 %; and the length, read as the extent plus
# dx, read a turned bar 1.4 % long before it moved.
sphlua_deck_run("deck: taylor2d, square lattice turned by 30 degrees" taylor2d_rot30 ${TAYLOR2D} rotation=30 snapshots=1)
sphlua_deck_run("deck: taylor2d, hexagonal lattice turned by 45 degrees" taylor2d_hex45 ${TAYLOR2D}
  lattice=hexagonal rotation=45 snapshots=1)
sphlua_deck_check("deck: taylor2d's final shape does not depend on the lattice's orientation"
  "taylor2d;taylor2d_rot30;taylor2d_hex45"
  T=${ROUT}/taylor2d/summary.json R=${ROUT}/taylor2d_rot30/summary.json H=${ROUT}/taylor2d_hex45/summary.json
    "abs(R.final_length / T.final_length - 1) < 0.01" "abs(R.face_width / T.face_width - 1) < 0.03"
    "abs(H.final_length / T.final_length - 1) < 0.01" "abs(H.face_width / T.face_width - 1) < 0.03"
    "R.ke_fraction_final < 0.01" "H.ke_fraction_final < 0.01")

# A compression-only wall and frictionless contact between bodies both
# let the mushroom's rim lift off: the bar on a wall and the bar against its
# own mirror image (two bodies, the contact between bodies: another rule)
# end within 3 % in face width and 1 % in length of each other, and both
# with a face at least 0.15 W0 narrower than on the bonded mirror, which
# holds the rim down by tension. Measured at this dx: faces 2.003 (wall),
# 2.043 (image), 2.268 (bonded) W0; lengths 0.8225, 0.8257, 0.8168 L0.
sphlua_deck_run("deck: taylor2d, compression-only wall" taylor2d_wall ${TAYLOR2D} wall=wall snapshots=1)
sphlua_deck_run("deck: taylor2d, against its mirror image" taylor2d_image ${TAYLOR2D} wall=body snapshots=1)
sphlua_deck_check("deck: taylor2d on a compression-only wall ends as against its own image"
  "taylor2d;taylor2d_wall;taylor2d_image"
  T=${ROUT}/taylor2d/summary.json W=${ROUT}/taylor2d_wall/summary.json B=${ROUT}/taylor2d_image/summary.json
    "abs(B.final_length / W.final_length - 1) < 0.01" "abs(B.face_width / W.face_width - 1) < 0.03"
    "W.face_width < T.face_width - 0.15" "B.face_width < T.face_width - 0.15")

# P4 with Coulomb friction on the wall (mu = 0.3), at the coarse dx = 0.77 mm
# (0.6 s a run): friction holds the face back, so it spreads less than on the
# frictionless wall, and the heat it makes is a visible part of the impact
# energy. Measured: face/W0 2.10 frictionless, 1.64 with mu = 0.3, friction
# heat 8.7 % of the initial kinetic energy.
sphlua_deck_run("deck: taylor2d coarse, frictionless wall" taylor2d_coarse ${TAYLOR2D} dx=0.00077 snapshots=1)
sphlua_deck_run("deck: taylor2d coarse, wall friction 0.3" taylor2d_friction ${TAYLOR2D} dx=0.00077 snapshots=1 friction=0.3)
sphlua_deck_check("deck: taylor2d wall friction narrows the face" "taylor2d_coarse;taylor2d_friction"
  F0=${ROUT}/taylor2d_coarse/summary.json F=${ROUT}/taylor2d_friction/summary.json
    "F.face_width < F0.face_width - 0.3" "F.ke_fraction_final < 0.01"
    "0.03 < F.friction_heat_fraction < 0.3")

# P6 at dx = 2 mm (5 particles through the depth), AV off: a regression guard,
# not a validation. The issue's criteria: the permanent tip deflection within
# 30 % of the rigid-plastic 16.6 mm (measured 0.72 of it) and growing like
# V0^2 from 5 to 10 m/s (measured ratio 4.2). At this resolution the elastic
# cantilever is 2x too stiff (docs/validation.md P6: half period 3.97 ms against the
# Euler-Bernoulli 5.67 ms) and AV off's deflection rests on particle-scale
# stress noise; with AV on it keeps only 0.36 of the rigid-plastic value.
# The validation is the dx = 1 mm row of docs/validation.md P6 against the elastic-plastic
# reference of tools/parkes_reference.py (18.4 mm at V0 = 10, 1.11 x
# rigid-plastic; W(10)/W(5) = 5.5, not 4), too slow for CI (~20 min a run).
# That reference is why "below rigid-plastic" is no longer asserted.
set(PARKES ${PROJECT_SOURCE_DIR}/decks/parkes.lua)
foreach(v 5 10)
  sphlua_deck_run("deck: parkes AV off at V0 = ${v}" parkes_${v} ${PARKES} dx=0.002 av=false V0=${v} snapshots=1)
endforeach()
sphlua_deck_check("deck: parkes tip deflection near rigid-plastic and growing with V0^2" "parkes_5;parkes_10"
  A=${ROUT}/parkes_5/summary.json B=${ROUT}/parkes_10/summary.json
    "abs(B.tip_deflection_ratio - 1) < 0.3"
    "3.4 < B.tip_deflection_mm / A.tip_deflection_mm < 4.6" "B.hinge_x_mm < 10")

# The drop deck (docs/contact.md, results/drop): an elastic body on a
# compression-only wall at 10 particles per radius, AV off.
set(DROP ${PROJECT_SOURCE_DIR}/decks/drop.lua)
# The wall is the body's mirror image as a body: a rod striking a second rod
# (body-body contact) rebounds as the rod on the wall does, to the last digit
# of the summary, and both keep the 15 % the dispersion of the step wave
# leaves as vibration at 2 x 10 particles (a mass-spring chain keeps 7 %:
# tools/chain_rebound.py).
sphlua_deck_run("deck: drop, rod on a wall" drop_rod ${DROP} dim=1 snapshots=1)
sphlua_deck_run("deck: drop, rod on its image as a second body" drop_rod_body ${DROP} dim=1 wall=body snapshots=1)
sphlua_deck_check("deck: drop, the wall acts as the body's mirror image would" "drop_rod;drop_rod_body"
  W=${ROUT}/drop_rod/summary.json B=${ROUT}/drop_rod_body/summary.json
    "abs(B.ke_recovery - W.ke_recovery) < 1e-12" "abs(B.contact_time_s - W.contact_time_s) < 1e-12"
    "W.energy_drift_max < 1e-3" "0.84 < W.ke_recovery < 0.86" "abs(W.contact_time_err) < 0.01")
# A disc of concentric rings meets the wall as a round body: the square
# lattice's bottom row is a flat punch some sqrt(8 R dx) = 9 dx wide, stiffer
# than Hertz's contact (measured: contact time -22 % against -16 % on rings,
# rigid-body kinetic energy 0.875 against 0.907).
sphlua_deck_run("deck: drop, disc of a square lattice" drop_disc ${DROP} dim=2 snapshots=1)
# Between bodies with strength the pairs across the interface carry only the
# normal part of their stress force and strain (frictionless, along a local
# interface normal: physics/contact_normal.hpp); on a wall the mirror ghosts
# carry the whole stress. A disc and a sphere striking their images rebound
# as from the wall all the same (measured: rebound velocity +0.19 % and
# +0.03 %); a rule along each pair's own direction instead left the sphere
# stuck to its image (never released, 0.28 of its kinetic energy kept).
sphlua_deck_run("deck: drop, disc on its image as a second body" drop_disc_body ${DROP} dim=2 wall=body snapshots=1)
sphlua_deck_run("deck: drop, sphere on a wall" drop_sphere ${DROP} dim=3 snapshots=1)
sphlua_deck_run("deck: drop, sphere on its image as a second body" drop_sphere_body ${DROP} dim=3 wall=body snapshots=1)
sphlua_deck_check("deck: drop, a disc and a sphere rebound from their images as from a wall"
  "drop_disc;drop_disc_body;drop_sphere;drop_sphere_body"
  DW=${ROUT}/drop_disc/summary.json DB=${ROUT}/drop_disc_body/summary.json
  SW=${ROUT}/drop_sphere/summary.json SB=${ROUT}/drop_sphere_body/summary.json
    "DB.released == 1" "SB.released == 1"
    "abs(DB.rebound_velocity / DW.rebound_velocity - 1) < 0.005"
    "abs(SB.rebound_velocity / SW.rebound_velocity - 1) < 0.005"
    "DB.energy_drift_max < 1e-3" "SB.energy_drift_max < 1e-3")
sphlua_deck_run("deck: drop, disc of rings" drop_disc_rings ${DROP} dim=2 lattice=shells snapshots=1)
sphlua_deck_check("deck: drop, a round surface meets the wall closer to Hertz" "drop_disc;drop_disc_rings"
  Q=${ROUT}/drop_disc/summary.json S=${ROUT}/drop_disc_rings/summary.json
    "S.contact_time_err > -0.18" "Q.contact_time_err < -0.2" "S.ke_recovery > 0.9" "Q.ke_recovery < 0.89"
    "S.energy_drift_max < 1e-3" "S.min_internal_energy_J >= 0" "abs(S.radius_effective_m / 0.01 - 1) < 0.01")
# At 30 particles per radius a particle-scale mode grows where the disc is
# pressed on the wall with h = 1.3 dx (rows pairing; it grows with n: rigid
# kinetic energy 0.93, 0.81, 0.56 at n = 20, 40, 80); h = 2 dx keeps it a
# quarter as large (measured 0.026 against 0.0065 of the impact's energy).
sphlua_deck_run("deck: drop, disc at n = 30" drop_disc30 ${DROP} dim=2 n=30 snapshots=1)
sphlua_deck_run("deck: drop, disc at n = 30, hdx = 2" drop_disc30_h2 ${DROP} dim=2 n=30 hdx=2.0 snapshots=1)
sphlua_deck_check("deck: drop, h = 2 dx keeps the wall's particle-scale mode small" "drop_disc30;drop_disc30_h2"
  A=${ROUT}/drop_disc30/summary.json B=${ROUT}/drop_disc30_h2/summary.json
    "A.vibration_particle_scale > 3 * B.vibration_particle_scale" "B.ke_recovery > A.ke_recovery + 0.02"
    "B.energy_drift_max < 1e-3")
# The conservative correction on a wall: its energy term balances with the
# planes' ghosts (each ghost spreads its packet with its source's Shepard
# sum), so the rod on the wall keeps energy as on its image as a body, to the
# last digit (measured: drift 2.4e-4 both; 2.1e-3 on the wall when a ghost's
# Shepard sum had only its owned neighbours), and its internal energy stays
# at the leapfrog's round-off (min e -0.01 J/kg; -1.8 J/kg when the energy
# term used each particle's own velocity).
sphlua_deck_run("deck: drop, rod on a wall, conservative correction" drop_rod_cons
  ${DROP} dim=1 av=true correction=shaw-reid form=conservative snapshots=1)
sphlua_deck_run("deck: drop, rod on its image, conservative correction" drop_rod_cons_body
  ${DROP} dim=1 av=true correction=shaw-reid form=conservative wall=body snapshots=1)
sphlua_deck_check("deck: drop, the conservative correction keeps energy on a wall as on a body"
  "drop_rod_cons;drop_rod_cons_body"
  W=${ROUT}/drop_rod_cons/summary.json B=${ROUT}/drop_rod_cons_body/summary.json
    "abs(W.energy_drift_max - B.energy_drift_max) < 1e-9" "W.energy_drift_max < 5e-4"
    "abs(W.ke_recovery - B.ke_recovery) < 1e-9" "W.min_specific_internal_energy > -0.1")
