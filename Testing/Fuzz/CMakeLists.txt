# libFuzzer targets for the kernel (GEOSKETCH_FUZZ=ON; clang only).
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DGEOSKETCH_FUZZ=ON \
#     -DGEOSKETCH_SANITIZE=address,undefined -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target geosketch_fuzzers
#   ctest --test-dir build-fuzz -R 'Fuzz.*\.regressions'   # the saved reproducers
#   ctest --test-dir build-fuzz -R 'Fuzz.*\.run'           # a fixed seed and number of inputs each
#
# FuzzDocumentReader: parseMapDocument / parseSectionDocument must return or throw
#   geosketch::DocumentError; a parsed map must parse again after formatMapDocument.
# FuzzInterpret: interpretMap and interpretationReport(...).dump() on small maps.
# FuzzModel: GeologicModel::build and rockAt on small maps.
# FuzzLayerCake: the layer-cake workflow (operations to extruded, textured
#   blocks) on small section sketches; the blocks must fill the box.
# FuzzCsgTetrahedra: csgTetrahedra on small random grids, functions and sets
#   that tile the grid's box (CsgFuzzCase.h); closed, oriented surfaces whose
#   volumes add up to the box's.
# FuzzRockSolids: rockSolids on the models of small random map documents
#   (RockFuzzCase.h); closed, oriented solids that tile the model box.
# (These two build their case from the bytes, FuzzBytes.h, so any input is
# a case; FuzzRockSolids also reads a map document. FuzzCsgTetrahedra starts
# from the kept reproducers only, FuzzRockSolids from the maps as well.)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GEOSKETCH_FUZZ needs clang (libFuzzer); configure with CC=clang CXX=clang++")
endif ()

# A Fuzz*.run test is reproducible by default: libFuzzer's random generator
# from a fixed seed, a fixed number of inputs and a fresh working corpus, so
# that a run passes or fails by the code alone (the same inputs here as on
# any other machine) and CI never turns red for a finding of chance. To hunt
# for new bugs, set GEOSKETCH_FUZZ_SEED to 0 (a new seed each run) and
# GEOSKETCH_FUZZ_SECONDS to a time: the runs then fuzz for that long each.
set(GEOSKETCH_FUZZ_SEED 1 CACHE STRING
  "libFuzzer's -seed for the Fuzz*.run tests (0: a random seed each run)")
set(GEOSKETCH_FUZZ_SECONDS 0 CACHE STRING
  "When above 0, each Fuzz*.run test fuzzes for this long (-max_total_time, seconds) instead of a fixed number of inputs")
set(GEOSKETCH_FUZZ_RUNS_SCALE 1 CACHE STRING
  "The fixed number of inputs of each Fuzz*.run test, times this (an integer)")
option(GEOSKETCH_FUZZ_ASSERTIONS
  "Keep assert(), CGAL_assertion and Eigen assertions on in the fuzzed kernel libraries (undefine NDEBUG)"
  ON)

# Coverage feedback: libFuzzer only sees the edges of code compiled with sanitizer
# coverage, and the interesting code lives in the kernel libraries, not in the
# small target files. Instrument them too (-fsanitize=fuzzer-no-link: coverage
# without libFuzzer's main; the callbacks resolve against the fuzz executables).
set(geosketch_fuzz_kernel_libraries GeoSketchCoreKernel GeoSketchInterpretationKernel GeoSketchImplicitKernel
  GeoSketchLayerCakeKernel)
foreach (lib IN LISTS geosketch_fuzz_kernel_libraries)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  if (GEOSKETCH_FUZZ_ASSERTIONS)
    # CGAL_assertion / CGAL_precondition are compiled out under NDEBUG
    # (RelWithDebInfo); a failing one is a finding, so keep them.
    target_compile_options(${lib} PRIVATE -UNDEBUG)
  endif ()
endforeach ()
# (CGAL's arrangement and UBSan's vptr check: see Modules/Interpretation/Kernel/CMakeLists.txt.)

set(geosketch_fuzz_dict "${CMAKE_CURRENT_SOURCE_DIR}/json.dict")
set(geosketch_fuzz_crashes "${CMAKE_SOURCE_DIR}/Testing/Data/FuzzCrashes")

# The test driver, written into the build tree: runs a fuzzer on the saved
# reproducers (MODE=regressions) or fuzzes a bounded number of inputs (or time) from a seed corpus
# gathered at test time (MODE=run). Globbing at test time picks up files added
# to Data/ or FuzzCrashes/ without re-configuring.
set(geosketch_fuzz_driver "${CMAKE_CURRENT_BINARY_DIR}/FuzzDriver.cmake")
file(WRITE "${geosketch_fuzz_driver}" [==[
# Arguments (-D): MODE, FUZZER, WORK (a folder of the build tree), CRASHES,
# DICT (may be empty); MODE=run also SECONDS, DATA and EXAMPLES (folders of
# documents, may be empty), SEEDS (a folder of seed inputs: for the document
# fuzzers small hand-written maps of degenerate contacts, along the boundary,
# through corners, overlaps).
set(common -rss_limit_mb=2048 -timeout=10)
if (DICT)
  list(APPEND common "-dict=${DICT}")
endif ()
file(MAKE_DIRECTORY "${WORK}/artifacts")
if (MODE STREQUAL "regressions")
  file(GLOB inputs LIST_DIRECTORIES false "${CRASHES}/*")
  list(FILTER inputs EXCLUDE REGEX "/(README[^/]*|\\.[^/]*)$")
  if (NOT inputs)
    message(STATUS "no reproducers in ${CRASHES}: running the empty input only")
    file(REMOVE_RECURSE "${WORK}/empty")
    file(MAKE_DIRECTORY "${WORK}/empty")
    set(args -runs=0 "${WORK}/empty")
  else ()
    list(LENGTH inputs n)
    message(STATUS "running ${n} reproducers from ${CRASHES}")
    # libFuzzer runs each file argument once and exits non-zero at the first
    # crash, leak or timeout.
    set(args ${inputs})
  endif ()
elseif (MODE STREQUAL "run")
  set(seeds "${WORK}/seeds")
  set(corpus "${WORK}/corpus")
  file(REMOVE_RECURSE "${seeds}")
  file(MAKE_DIRECTORY "${seeds}" "${corpus}")
  set(data "")
  set(examples "")
  if (DATA)
    file(GLOB_RECURSE data LIST_DIRECTORIES false "${DATA}/*.json")
  endif ()
  if (EXAMPLES)
    file(GLOB examples LIST_DIRECTORIES false "${EXAMPLES}/*.json")
  endif ()
  set(small "")
  if (SEEDS)
    file(GLOB small LIST_DIRECTORIES false "${SEEDS}/*.json")
  endif ()
  file(GLOB crashes LIST_DIRECTORIES false "${CRASHES}/*")
  list(FILTER crashes EXCLUDE REGEX "/(README[^/]*|\\.[^/]*)$")
  set(k 0)
  foreach (f IN LISTS data examples small crashes)
    get_filename_component(name "${f}" NAME)
    # Numbered: files of different folders may share a name.
    configure_file("${f}" "${seeds}/${k}-${name}" COPYONLY)
    math(EXPR k "${k} + 1")
  endforeach ()
  # The first folder is the working corpus (new inputs are written there),
  # emptied first so that a run starts where any other does; the seeds
  # folder is only read.
  file(REMOVE_RECURSE "${corpus}")
  file(MAKE_DIRECTORY "${corpus}")
  if (SECONDS GREATER 0)
    message(STATUS "fuzzing ${SECONDS} s (seed ${SEED}) from ${k} seeds; working corpus ${corpus}")
    set(bound -max_total_time=${SECONDS})
  else ()
    message(STATUS "fuzzing ${RUNS} inputs (seed ${SEED}) from ${k} seeds; working corpus ${corpus}")
    set(bound -runs=${RUNS})
  endif ()
  set(args -seed=${SEED} ${bound} -print_final_stats=1 "${corpus}" "${seeds}")
else ()
  message(FATAL_ERROR "MODE must be regressions or run")
endif ()
# A fixed seed repeats the run only where addresses repeat too: libFuzzer
# takes compared values (pointers among them) as hints for its mutations, so
# the run is made without address-space randomisation (setarch -R, from
# util-linux) when a seed is given.
set(launcher "")
if (MODE STREQUAL "run" AND NOT SEED EQUAL 0)
  find_program(setarch setarch)
  if (setarch)
    execute_process(COMMAND uname -m OUTPUT_VARIABLE machine OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(launcher "${setarch}" "${machine}" -R)
  endif ()
endif ()
execute_process(
  COMMAND ${launcher} "${FUZZER}" ${common} "-artifact_prefix=${WORK}/artifacts/" ${args}
  WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE rc)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${rc}); reproducers are in ${WORK}/artifacts/")
endif ()
]==])

# The meshing kernel for the fuzzers: its sources but the CGAL units
# (RockVolumes.cxx, Mesh_3, and SectionCaps.cxx, a 2D triangulation), which
# nothing fuzzed calls and which would cost minutes of compiling; built
# with coverage and assertions like the kernel libraries above.
get_target_property(geosketch_meshing_sources GeoSketchMeshingKernel SOURCES)
get_target_property(geosketch_meshing_dir GeoSketchMeshingKernel SOURCE_DIR)
list(FILTER geosketch_meshing_sources EXCLUDE REGEX "(RockVolumes|SectionCaps)\\.cxx$")
list(TRANSFORM geosketch_meshing_sources PREPEND "${geosketch_meshing_dir}/")
add_library(GeoSketchFuzzMeshingKernel STATIC ${geosketch_meshing_sources})
target_include_directories(GeoSketchFuzzMeshingKernel PUBLIC "${geosketch_meshing_dir}")
target_link_libraries(GeoSketchFuzzMeshingKernel PUBLIC GeoSketchCoreKernel GeoSketchImplicitKernel)
target_compile_options(GeoSketchFuzzMeshingKernel PRIVATE -fsanitize=fuzzer-no-link)
if (GEOSKETCH_FUZZ_ASSERTIONS)
  target_compile_options(GeoSketchFuzzMeshingKernel PRIVATE -UNDEBUG)
endif ()
find_package(Threads REQUIRED)

set(FuzzDocumentReader_libraries GeoSketch::CoreKernel)
set(FuzzInterpret_libraries GeoSketch::InterpretationKernel)
set(FuzzModel_libraries GeoSketch::ImplicitKernel)
set(FuzzLayerCake_libraries GeoSketch::LayerCakeKernel)
set(FuzzCsgTetrahedra_libraries GeoSketchFuzzMeshingKernel Threads::Threads)
set(FuzzRockSolids_libraries GeoSketchFuzzMeshingKernel GeoSketch::InterpretationKernel Threads::Threads)
# The document fuzzers read JSON: the dictionary, and the maps and sections
# of Data/ and the shared examples as seeds. FuzzCsgTetrahedra reads bytes
# only; FuzzRockSolids bytes or a map document (its reproducers are maps).
foreach (name IN ITEMS FuzzDocumentReader FuzzInterpret FuzzModel FuzzLayerCake FuzzRockSolids)
  set(${name}_dict "${geosketch_fuzz_dict}")
  set(${name}_data "${GEOSKETCH_DATA_DIR}")
  set(${name}_examples "${GEOSKETCH_SHARED_DIR}/examples")
  set(${name}_seeds "${CMAKE_CURRENT_SOURCE_DIR}/Seeds")
endforeach ()
set(FuzzCsgTetrahedra_dict "")
set(FuzzCsgTetrahedra_data "")
set(FuzzCsgTetrahedra_examples "")
set(FuzzCsgTetrahedra_seeds "")
# The inputs of a reproducible run, each about a minute here (a 2-core
# machine, address and undefined-behaviour sanitizers).
set(FuzzDocumentReader_runs 120000)
set(FuzzInterpret_runs 40000)
set(FuzzModel_runs 50000)
set(FuzzLayerCake_runs 15000)
set(FuzzCsgTetrahedra_runs 130)
set(FuzzRockSolids_runs 7000)
foreach (name IN ITEMS FuzzDocumentReader FuzzInterpret FuzzModel FuzzLayerCake FuzzCsgTetrahedra FuzzRockSolids)
  math(EXPR ${name}_runs "${${name}_runs} * ${GEOSKETCH_FUZZ_RUNS_SCALE}")
endforeach ()
# `cmake --build build-fuzz --target geosketch_fuzzers` builds the fuzzers and
# the kernel libraries they need only (not the meshing kernel's CGAL units).
add_custom_target(geosketch_fuzzers)
foreach (name IN ITEMS FuzzDocumentReader FuzzInterpret FuzzModel FuzzLayerCake FuzzCsgTetrahedra FuzzRockSolids)
  add_executable(${name} ${name}.cxx)
  add_dependencies(geosketch_fuzzers ${name})
  target_link_libraries(${name} PRIVATE ${${name}_libraries})
  if (name MATCHES "^Fuzz(CsgTetrahedra|RockSolids)$")
    # (SolidProbes.h's badEdges and ThreadedFor.h, shared with the unit tests.)
    target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Kernel")
  endif ()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  if (GEOSKETCH_FUZZ_ASSERTIONS)
    target_compile_options(${name} PRIVATE -UNDEBUG)
  endif ()

  add_test(NAME ${name}.regressions
    COMMAND "${CMAKE_COMMAND}" -DMODE=regressions "-DFUZZER=$<TARGET_FILE:${name}>"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}.regressions"
      "-DCRASHES=${geosketch_fuzz_crashes}" "-DDICT=${${name}_dict}"
      -P "${geosketch_fuzz_driver}")
  set_tests_properties(${name}.regressions PROPERTIES LABELS "fuzz;fuzz-regressions" TIMEOUT 600)

  add_test(NAME ${name}.run
    COMMAND "${CMAKE_COMMAND}" -DMODE=run "-DFUZZER=$<TARGET_FILE:${name}>"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}.run"
      "-DSECONDS=${GEOSKETCH_FUZZ_SECONDS}" "-DSEED=${GEOSKETCH_FUZZ_SEED}" "-DRUNS=${${name}_runs}"
      "-DDATA=${${name}_data}"
      "-DEXAMPLES=${${name}_examples}" "-DSEEDS=${${name}_seeds}"
      "-DCRASHES=${geosketch_fuzz_crashes}" "-DDICT=${${name}_dict}"
      -P "${geosketch_fuzz_driver}")
  # -max_total_time is checked between inputs; leave room for a slow last one
  # (-timeout) and for the seeds. A fixed number of inputs takes about a
  # minute per scale here; allow five. (Each fuzzer is one process on one
  # core: with ctest -j they run side by side, each for its own wall time.)
  if (GEOSKETCH_FUZZ_SECONDS GREATER 0)
    math(EXPR geosketch_fuzz_test_timeout "${GEOSKETCH_FUZZ_SECONDS} + 300")
  else ()
    math(EXPR geosketch_fuzz_test_timeout "300 * ${GEOSKETCH_FUZZ_RUNS_SCALE} + 300")
  endif ()
  set_tests_properties(${name}.run PROPERTIES
    LABELS "fuzz;fuzz-run" TIMEOUT ${geosketch_fuzz_test_timeout})
endforeach ()
# The longest run first (ctest -j starts the costliest tests first), so that
# the others run beside it instead of after it: FuzzRockSolids.run meshes a
# model per input and takes about five minutes, the others one or less.
set_tests_properties(FuzzRockSolids.run PROPERTIES COST 1000)
