cmake_minimum_required(VERSION 3.25)
project(agvroute VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
# Rebuilds on a 2-core machine are slow: use ccache when it is there (scripts/setup.sh installs it).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(AGVROUTE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AGVROUTE_BUILD_BENCH "Build the Google Benchmark targets" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer, stopping at the first report (.ci/run builds
# the agvroute binary so in build-asan and runs the bad-input corpus through it).
option(AGVROUTE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(AGVROUTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Experiment sweeps under mpirun (src/experiments/mpi_world.hpp): MPI's C bindings, which
# FindMPI checks with a C compiler.
enable_language(C)
find_package(MPI REQUIRED COMPONENTS C)
find_package(tinyxml2 REQUIRED)  # openTCS plant import (src/io)
find_package(PahoMqttCpp REQUIRED)  # VDA 5050 over MQTT (src/vda5050/mqtt_link.cpp)

# The default plant and the D-Wave schedule are data files in the repo; they are compiled
# into the library so that the binary runs with no files beside it.
set(EMBED_DIR ${CMAKE_BINARY_DIR}/embedded)
function(embed_text_file input symbol)
  file(READ ${input} content)
  set(EMBED_SYMBOL ${symbol})
  set(EMBED_CONTENT "${content}")
  configure_file(${CMAKE_SOURCE_DIR}/cmake/embedded.cpp.in ${EMBED_DIR}/${symbol}.cpp @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${input})
endfunction()
embed_text_file(${CMAKE_SOURCE_DIR}/plants/default.json default_plant_json)
# The repo's other plants, so that `bench deadlock` and `bench robustness` run from any folder.
embed_text_file(${CMAKE_SOURCE_DIR}/plants/warehouse-two-way.json warehouse_two_way_plant_json)
embed_text_file(${CMAKE_SOURCE_DIR}/plants/mixed.json mixed_plant_json)
embed_text_file(${CMAKE_SOURCE_DIR}/src/render/replay_template.html replay_template_html)
file(GLOB EMBED_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/*.csv)
foreach(csv ${EMBED_SOURCES})
  get_filename_component(stem ${csv} NAME_WLE)
  string(MAKE_C_IDENTIFIER ${stem} ident)
  embed_text_file(${csv} ${ident}_csv)
endforeach()
file(GLOB EMBEDDED_CPP ${EMBED_DIR}/*.cpp)

# One library from the layers; each layer is a folder under src/ with its header(s).
# A layer may have sub-folders of its own (src/control/policies/).
file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER LIB_SOURCES EXCLUDE REGEX "/tests/")
# src/testing/ holds helpers for the tests (random instances); it is not part of the library.
list(FILTER LIB_SOURCES EXCLUDE REGEX "/src/testing/")
add_library(agvroute_lib STATIC ${LIB_SOURCES} ${EMBEDDED_CPP})
target_include_directories(agvroute_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
# mpi.h, included from C++, would pull in the deprecated C++ bindings: the C ones only.
target_compile_definitions(agvroute_lib PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
target_link_libraries(agvroute_lib PUBLIC nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE PkgConfig::CBC tinyxml2::tinyxml2 PahoMqttCpp::paho-mqttpp3 MPI::MPI_C)

add_executable(agvroute ${CMAKE_SOURCE_DIR}/app/main.cpp)
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/commands/*.cpp)
target_sources(agvroute PRIVATE ${APP_SOURCES})
target_include_directories(agvroute PRIVATE ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(agvroute PRIVATE agvroute_lib CLI11::CLI11)

if(AGVROUTE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/tests/*.cpp ${CMAKE_SOURCE_DIR}/app/tests/*.cpp
    ${CMAKE_SOURCE_DIR}/src/testing/*.cpp)
  add_executable(agvroute_tests ${TEST_SOURCES})
  target_link_libraries(agvroute_tests PRIVATE agvroute_lib GTest::gtest_main)
  target_compile_definitions(agvroute_tests PRIVATE
    AGVROUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    AGVROUTE_BINARY="$<TARGET_FILE:agvroute>")
  add_dependencies(agvroute_tests agvroute)
  gtest_discover_tests(agvroute_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # VDA 5050 end to end: Mosquitto on a free loopback port, `serve` and `fleet-sim` (tests/e2e/vda5050_e2e.py);
  # the log checker validates every message and replays the reported positions.
  add_executable(vda5050_log_check ${CMAKE_SOURCE_DIR}/tests/e2e/vda5050_log_check.cpp)
  target_link_libraries(vda5050_log_check PRIVATE agvroute_lib)
  find_program(MOSQUITTO_EXECUTABLE mosquitto PATHS /usr/sbin)
  find_package(Python3 COMPONENTS Interpreter)
  foreach(mode plain faults fuzz)
    add_test(NAME e2e.vda5050_${mode}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/e2e/vda5050_e2e.py --mode ${mode}
        --agvroute $<TARGET_FILE:agvroute> --checker $<TARGET_FILE:vda5050_log_check>
        --mosquitto ${MOSQUITTO_EXECUTABLE} --work ${CMAKE_BINARY_DIR}/e2e-vda5050-${mode})
    set_tests_properties(e2e.vda5050_${mode} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  endforeach()
  # The replay viewer driven in headless Chromium (tests/e2e/); it fails, never skips, when
  # Node.js, its packages (npm ci, run by scripts/setup.sh) or Chromium are missing.
  find_program(NODE_EXECUTABLE NAMES node nodejs)
  if(NODE_EXECUTABLE)
    add_test(NAME e2e.replay_in_chromium
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/e2e/replay.test.mjs
        --agvroute $<TARGET_FILE:agvroute> --work ${CMAKE_BINARY_DIR}/e2e-replay)
    add_test(NAME e2e.replay_faults_in_chromium
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/e2e/faults.test.mjs
        --agvroute $<TARGET_FILE:agvroute> --work ${CMAKE_BINARY_DIR}/e2e-faults)
    add_test(NAME e2e.replay_string_ids_in_chromium
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/e2e/replay.test.mjs
        --agvroute $<TARGET_FILE:agvroute> --work ${CMAKE_BINARY_DIR}/e2e-replay-string-ids
        --plant ${CMAKE_SOURCE_DIR}/tests/e2e/string-id-plant.json --agvs 8 --iterations 30)
  else()
    message(WARNING "node not found: the end-to-end replay test will fail (run scripts/setup.sh)")
    add_test(NAME e2e.replay_in_chromium COMMAND ${CMAKE_COMMAND} -E false)
    add_test(NAME e2e.replay_string_ids_in_chromium COMMAND ${CMAKE_COMMAND} -E false)
    add_test(NAME e2e.replay_faults_in_chromium COMMAND ${CMAKE_COMMAND} -E false)
  endif()
  set_tests_properties(e2e.replay_in_chromium e2e.replay_string_ids_in_chromium e2e.replay_faults_in_chromium
    PROPERTIES TIMEOUT 300)
  # The reproduction pipeline in its --quick mode (src/experiments/, tools/plot_results.py):
  # it fails unless every CSV, figure and a report matching the CSVs is written.
  add_test(NAME experiment.reproduce_quick
    COMMAND agvroute experiment reproduce --quick --out ${CMAKE_BINARY_DIR}/experiment-quick
      --script ${CMAKE_SOURCE_DIR}/tools/plot_results.py)
  set_tests_properties(experiment.reproduce_quick PROPERTIES TIMEOUT 900)
  # The committed report must say what the committed CSVs say.
  add_test(NAME experiment.committed_report_matches_csvs
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/plot_results.py --check
      ${CMAKE_SOURCE_DIR}/docs/results ${CMAKE_SOURCE_DIR}/docs/results.md)
  # ... and the current code must still produce those CSVs: the last job of each experiment
  # is run again and compared, measured times aside (tools/check_reproducible.py).
  add_test(NAME experiment.committed_results_reproduce
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_reproducible.py $<TARGET_FILE:agvroute>
      ${CMAKE_SOURCE_DIR}/docs/results)
  set_tests_properties(experiment.committed_results_reproduce PROPERTIES TIMEOUT 900)
  # Experiment sweeps under mpirun: -n 1, -n 2 and no mpirun write the same CSV files.
  add_test(NAME experiment.mpi_ranks_identical
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_mpi_experiment.py $<TARGET_FILE:agvroute>)
  set_tests_properties(experiment.mpi_ranks_identical PROPERTIES TIMEOUT 300)
  # The split of a robustness run's shortfall into routing and task mix, on a made-up runs file.
  add_test(NAME tools.robustness_gaps
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/robustness_gaps.py --self-test)
  # Bad inputs (tests/bad_inputs/AREA/cases.tsv): each must be refused with exit 2, one line
  # naming the file or flag, nothing written (tools/check_bad_inputs.py).
  file(GLOB BAD_INPUT_AREAS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bad_inputs/*/cases.tsv)
  foreach(cases ${BAD_INPUT_AREAS})
    get_filename_component(area_dir ${cases} DIRECTORY)
    get_filename_component(area ${area_dir} NAME)
    add_test(NAME bad_inputs.${area}
      COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_bad_inputs.py $<TARGET_FILE:agvroute> ${area_dir})
  endforeach()
endif()

if(AGVROUTE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(BENCH_SOURCES)
    add_executable(agvroute_bench ${BENCH_SOURCES})
    target_link_libraries(agvroute_bench PRIVATE agvroute_lib benchmark::benchmark)
    target_compile_definitions(agvroute_bench PRIVATE AGVROUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()
