# The documentation and the picture tools: the tree speaks of nothing outside it,
# the README's tutorial is the shipped deck and runs, tools/plot draws real runs.
# Debian's python3 runs the checks (h5py, matplotlib, Pillow from tools/bootstrap.sh).
set(DOCS_PYTHON /usr/bin/python3)
set(DOCS_DIR ${CMAKE_CURRENT_LIST_DIR})
set(DOUT ${CMAKE_BINARY_DIR}/test-out/docs)
set(PLOT ${PROJECT_SOURCE_DIR}/tools/plot)
set(PICTURE ${DOCS_PYTHON} ${DOCS_DIR}/check_picture.py)

add_test(NAME "docs: no work-log words or outside references in the tracked files"
  COMMAND ${DOCS_PYTHON} ${DOCS_DIR}/check_tree.py ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: no work-log words or outside references in the tracked files"
  PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME "docs: README's tutorial is decks/disc_on_plate.lua, its links exist, its test command is CI's"
  COMMAND ${DOCS_PYTHON} ${DOCS_DIR}/check_readme.py ${PROJECT_SOURCE_DIR})

# The tutorial deck, coarse (dx = 1 mm, 50 us, under a second): the disc
# rebounds off the plate and dents it, the conservative correction keeps the
# total energy, and the deck prints where its picture comes from.
set(DISC ${PROJECT_SOURCE_DIR}/decks/disc_on_plate.lua)
add_test(NAME "docs: tutorial deck runs (coarse) and prints its picture command"
  COMMAND sphlua ${DISC} dx=1e-3 --out ${DOUT}/disc)
set_tests_properties("docs: tutorial deck runs (coarse) and prints its picture command" PROPERTIES
  FIXTURES_SETUP docs_disc PASS_REGULAR_EXPRESSION "picture: tools/plot snapshot .*disc --field eps_p")
add_test(NAME "docs: tutorial deck's disc rebounds, dents the plate, keeps energy"
  COMMAND ${DOCS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/regression/check_summary.py
    D=${DOUT}/disc/summary.json
    "D.rebound_velocity > 0" "D.crater_depth_mm > 0.05" "D.plate_max_eps_p > 0.01"
    "D.energy_drift < 0.01" "D.disc_ke_fraction < 0.9")
set_tests_properties("docs: tutorial deck's disc rebounds, dents the plate, keeps energy" PROPERTIES
  FIXTURES_REQUIRED docs_disc)
add_test(NAME "docs: tutorial deck --dry-run lists the passes it asks for"
  COMMAND sphlua ${DISC} --dry-run)
set_tests_properties("docs: tutorial deck --dry-run lists the passes it asks for" PROPERTIES
  PASS_REGULAR_EXPRESSION "Monaghan AV.*\n(.*\n)*.*correction: Shaw-Reid")

# The default deck's run ends with the command that draws its picture.
add_test(NAME "docs: rods deck prints where its picture is"
  COMMAND sphlua ${PROJECT_SOURCE_DIR}/decks/rods.lua n=50 snapshots=4 --out ${DOUT}/rods)
set_tests_properties("docs: rods deck prints where its picture is" PROPERTIES
  FIXTURES_SETUP docs_rods PASS_REGULAR_EXPRESSION "picture: tools/plot snapshot .*rods")

# A coarse 3-D run: the Taylor bar at dx = 1.6 mm, 20 us.
add_test(NAME "docs: taylor3d coarse run for the plots"
  COMMAND sphlua ${PROJECT_SOURCE_DIR}/decks/taylor3d.lua dx=0.0016 t_end=2e-5 snapshots=2 --out ${DOUT}/taylor3d)
set_tests_properties("docs: taylor3d coarse run for the plots" PROPERTIES FIXTURES_SETUP docs_t3d)

# tools/plot on those runs: name, the run's fixture, the picture, its size, the fewest
# distinct colours it must have, then tools/plot's arguments.
function(docs_plot name fixture file size min_colours)
  string(REPLACE "x" ";" wh ${size})
  list(GET wh 0 w)
  list(GET wh 1 h)
  string(MAKE_C_IDENTIFIER "plot_${name}" made)
  add_test(NAME "plot: ${name}" COMMAND ${PLOT} ${ARGN} --size ${size})
  add_test(NAME "plot: ${name}, picture size and content"
    COMMAND ${PICTURE} ${file} ${w} ${h} --min-colours ${min_colours})
  set_tests_properties("plot: ${name}" PROPERTIES FIXTURES_REQUIRED ${fixture} FIXTURES_SETUP ${made})
  set_tests_properties("plot: ${name}, picture size and content" PROPERTIES FIXTURES_REQUIRED ${made})
endfunction()
docs_plot("1-D series against time" docs_rods ${DOUT}/rods_series.png 800x500 20
  series ${DOUT}/rods ke contact_force interface_stress --png ${DOUT}/rods_series.png)
docs_plot("1-D snapshots, a strip of frames" docs_rods ${DOUT}/rods_v.png 1000x400 20
  snapshot ${DOUT}/rods --field v --frames 3 --png ${DOUT}/rods_v.png)
docs_plot("2-D particles at true size, eps_p at two times" docs_disc ${DOUT}/disc_eps_p.png 1200x500 100
  snapshot ${DOUT}/disc --field eps_p --time 1e-5 5e-5 --png ${DOUT}/disc_eps_p.png)
# A strip of frames at the default size (1200x800) and with --cols 2: a grid
# that fills the picture (the tutorial's picture command), not one column
# beside an empty half, nor rows with a band of nothing between them.
foreach(layout "default" "cols2")
  set(strip ${DOUT}/disc_strip_${layout}.png)
  set(cols_arg)
  if(layout STREQUAL "cols2")
    set(cols_arg --cols 2)
  endif()
  add_test(NAME "plot: 2-D strip of 4 frames, ${layout} layout"
    COMMAND ${PLOT} snapshot ${DOUT}/disc --field eps_p --frames 4 ${cols_arg} --png ${strip})
  add_test(NAME "plot: 2-D strip of 4 frames, ${layout} layout, the frames fill the picture"
    COMMAND ${PICTURE} ${strip} 1200 800 --min-colours 100 --panels 4)
  set_tests_properties("plot: 2-D strip of 4 frames, ${layout} layout" PROPERTIES
    FIXTURES_REQUIRED docs_disc FIXTURES_SETUP plot_strip_${layout})
  set_tests_properties("plot: 2-D strip of 4 frames, ${layout} layout, the frames fill the picture" PROPERTIES
    FIXTURES_REQUIRED plot_strip_${layout})
endforeach()
docs_plot("3-D slice, a tensor component" docs_t3d ${DOUT}/t3d_slice.png 600x900 60
  snapshot ${DOUT}/taylor3d --field S.zz --png ${DOUT}/t3d_slice.png)
docs_plot("3-D projection" docs_t3d ${DOUT}/t3d_proj.png 700x700 60
  snapshot ${DOUT}/taylor3d --project --field v --normal x --png ${DOUT}/t3d_proj.png)

add_test(NAME "plot: 2-D movie as a GIF" COMMAND ${PLOT} movie ${DOUT}/disc --field p --gif --frames 6 --size 400x300
  --file ${DOUT}/disc.gif)
add_test(NAME "plot: 2-D movie as a GIF, frames and content"
  COMMAND ${PICTURE} ${DOUT}/disc.gif 400 300 --min-colours 20 --min-frames 6)
set_tests_properties("plot: 2-D movie as a GIF" PROPERTIES FIXTURES_REQUIRED docs_disc FIXTURES_SETUP plot_gif)
set_tests_properties("plot: 2-D movie as a GIF, frames and content" PROPERTIES FIXTURES_REQUIRED plot_gif)

add_test(NAME "plot: an unknown field is refused, naming the fields there are"
  COMMAND ${PLOT} snapshot ${DOUT}/disc --field epsp)
set_tests_properties("plot: an unknown field is refused, naming the fields there are" PROPERTIES
  FIXTURES_REQUIRED docs_disc WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "no field 'epsp'.*eps_p")
add_test(NAME "plot: --help" COMMAND ${PLOT} snapshot --help)
set_tests_properties("plot: --help" PROPERTIES PASS_REGULAR_EXPRESSION "--frames")

# An MP4 needs ffmpeg: with it, the movie is written; without it, tools/plot says so.
find_program(SPHLUA_FFMPEG ffmpeg)
if(SPHLUA_FFMPEG)
  add_test(NAME "plot: 2-D movie as an MP4 (ffmpeg)"
    COMMAND ${PLOT} movie ${DOUT}/disc --field p --mp4 --frames 4 --size 400x300 --file ${DOUT}/disc.mp4)
  set_tests_properties("plot: 2-D movie as an MP4 (ffmpeg)" PROPERTIES
    FIXTURES_REQUIRED docs_disc PASS_REGULAR_EXPRESSION "wrote .*disc.mp4")
else()
  add_test(NAME "plot: an MP4 without ffmpeg says what is missing"
    COMMAND ${PLOT} movie ${DOUT}/disc --field p --mp4 --file ${DOUT}/disc.mp4)
  set_tests_properties("plot: an MP4 without ffmpeg says what is missing" PROPERTIES
    FIXTURES_REQUIRED docs_disc PASS_REGULAR_EXPRESSION "needs ffmpeg, which is not installed.*--gif")
endif()
