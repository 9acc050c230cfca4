cmake_minimum_required(VERSION 3.25)
project(opendraw LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# OSMesa exports every gl* entry point; never link libGL next to it (two GL libraries in one process clash).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# Report figures (src/plot) and the work-precision benchmark's plot (Debian: libcairo2-dev).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_options(-Wall -Wextra)
# -DOPENDRAW_NATIVE=ON compiles for the building machine's CPU (AVX2 and FMA on the hosts here):
# 1.1-1.4x faster runs (docs/results/integrators-record.md, "A build for the machine it runs on"; scripts/bench-native.sh).
# Off by default: such a binary may not start on an older CPU (sweeps sharded over a cluster),
# and its rounding differs, which moves cases at a tipping point (Fig 15's 6 s grammage case runs
# away under it); the gallery and the figure numbers are the generic build's.
option(OPENDRAW_NATIVE "Compile for the building machine's CPU (-march=native)" OFF)
if(OPENDRAW_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native OPENDRAW_HAS_MARCH_NATIVE)
  if(OPENDRAW_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# Sanitizer and fuzz builds (scripts/fuzz.sh, scripts/sanitize.sh; off in the normal build).
# OPENDRAW_SANITIZE instruments everything with ASan and UBSan; OPENDRAW_FUZZ adds the libFuzzer
# targets of fuzz/ (clang only) and implies it.
option(OPENDRAW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OPENDRAW_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)
if(OPENDRAW_SANITIZE OR OPENDRAW_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(OPENDRAW_SANITIZED=1)  # tests with wall-time watchdogs allow for the slowdown
endif()
if(OPENDRAW_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Everything but main() goes into one library that the tool, the tests and the benchmarks share.
file(GLOB_RECURSE OPENDRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER OPENDRAW_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
# Shaders are compiled into the binary from shaders/*.vert|frag.
file(GLOB OPENDRAW_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(OPENDRAW_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(OUTPUT ${OPENDRAW_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUT=${OPENDRAW_SHADER_CPP}
          -P ${CMAKE_SOURCE_DIR}/shaders/embed.cmake
  DEPENDS ${OPENDRAW_SHADERS} ${CMAKE_SOURCE_DIR}/shaders/embed.cmake
  COMMENT "Embedding shaders")
# The build's identity for checkpoints: regenerated whenever a source, a shader or the flags change.
file(GLOB_RECURSE OPENDRAW_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.hpp)
set(OPENDRAW_BUILD_ID_CPP ${CMAKE_BINARY_DIR}/generated/build_id.cpp)
set(OPENDRAW_BUILD_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE}} sanitize=${OPENDRAW_SANITIZE} fuzz=${OPENDRAW_FUZZ}")
add_custom_command(OUTPUT ${OPENDRAW_BUILD_ID_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${OPENDRAW_BUILD_ID_CPP} "-DFLAGS=${OPENDRAW_BUILD_FLAGS}"
          -P ${CMAKE_SOURCE_DIR}/cmake/build_id.cmake
  DEPENDS ${OPENDRAW_SOURCES} ${OPENDRAW_HEADERS} ${OPENDRAW_SHADERS} ${CMAKE_SOURCE_DIR}/src/app/main.cpp
          ${CMAKE_SOURCE_DIR}/cmake/build_id.cmake
  COMMENT "Hashing the sources for the build id")
add_library(opendraw_core STATIC ${OPENDRAW_SOURCES} ${OPENDRAW_SHADER_CPP} ${OPENDRAW_BUILD_ID_CPP})
target_include_directories(opendraw_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
# No code here reads errno after a math call; without it std::sqrt is one instruction and the
# force loops' square roots vectorise (the values are the same to the bit).
target_compile_options(opendraw_core PRIVATE -fno-math-errno)
target_link_libraries(opendraw_core PUBLIC Eigen3::Eigen yaml-cpp PNG::PNG PkgConfig::OSMESA PkgConfig::LIBAV
                      PkgConfig::FREETYPE PkgConfig::CAIRO Threads::Threads)

add_executable(opendraw src/app/main.cpp)
target_link_libraries(opendraw PRIVATE opendraw_core)

enable_testing()
include(GoogleTest)

# Labels by cost. "fast" (tests/test_*.cpp): every commit, about a minute. "medium"
# (tests/medium_*.cpp): figure checks of about a minute each. "stress" (below). The default suite
# (scripts/test.sh, .ci/run) is those three. "long" (tests/long_*.cpp): the paper's scheme over
# 40-60 s transients and at N = 160, minutes each, run by `scripts/test.sh --long`.
file(GLOB OPENDRAW_FAST_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.cpp)
add_executable(opendraw_tests ${OPENDRAW_FAST_TESTS})
target_link_libraries(opendraw_tests PRIVATE opendraw_core GTest::gtest_main)
target_compile_definitions(opendraw_tests PRIVATE
  OPENDRAW_BIN="$<TARGET_FILE:opendraw>"
  OPENDRAW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(opendraw_tests opendraw)
gtest_discover_tests(opendraw_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)

# The other labels, one executable each from tests/<label>_*.cpp: "stress" (the stability grid
# of N, nu and speed, and steps past the limit) and "fuzz" (the physics fuzz: random valid
# parameter sets under every integrator) are in the default suite with "medium"; "long" is not.
# COST: start the longer tests first so they overlap the shorter ones under ctest -j.
set(OPENDRAW_COST_medium 10000)
set(OPENDRAW_COST_long 20000)
set(OPENDRAW_COST_stress 5000)
set(OPENDRAW_COST_fuzz 4000)
# "slurm": opendraw's job scripts on a real one-node Slurm that the test starts and stops
# (scripts/test.sh --slurm; skipped, exit 77, only where it cannot start).
add_test(NAME Slurm.ShardsMergeAndRequeueOnARealSlurm
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_cluster_test.sh $<TARGET_FILE:opendraw>)
set_tests_properties(Slurm.ShardsMergeAndRequeueOnARealSlurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1500)
foreach(kind medium long stress fuzz)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${kind}_*.cpp)
  if(tests)
    add_executable(opendraw_${kind}_tests ${tests})
    target_link_libraries(opendraw_${kind}_tests PRIVATE opendraw_core GTest::gtest_main)
    target_compile_definitions(opendraw_${kind}_tests PRIVATE OPENDRAW_BIN="$<TARGET_FILE:opendraw>"
                               OPENDRAW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(opendraw_${kind}_tests opendraw)
    gtest_discover_tests(opendraw_${kind}_tests PROPERTIES LABELS ${kind} COST ${OPENDRAW_COST_${kind}} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Benchmarks: built on request (`cmake --build build --target bench`), never run by ctest.
add_executable(bench_render_pipeline EXCLUDE_FROM_ALL bench/render_pipeline.cpp)
target_link_libraries(bench_render_pipeline PRIVATE opendraw_core)

set(OPENDRAW_BENCHES bench_render_pipeline bench_work_precision bench_stability bench_checkpoint)
add_executable(bench_checkpoint EXCLUDE_FROM_ALL bench/checkpoint.cpp)
target_link_libraries(bench_checkpoint PRIVATE opendraw_core)
# The stability report beside the stress label: the grid's runs as tables (docs/integrators.md, "Numerical stability").
add_executable(bench_stability EXCLUDE_FROM_ALL bench/stability.cpp)
target_link_libraries(bench_stability PRIVATE opendraw_core)
add_executable(bench_work_precision EXCLUDE_FROM_ALL bench/work_precision.cpp)
target_include_directories(bench_work_precision PRIVATE ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(bench_work_precision PRIVATE opendraw_core)
# Library peers for the work-precision comparison (Debian: libboost-dev, libsundials-dev).
# The main build never needs them.
option(OPENDRAW_PEERS "Build the work-precision benchmark with Boost odeint and SUNDIALS CVODE peers" OFF)
if(OPENDRAW_PEERS)
  find_package(Boost 1.74 REQUIRED)
  find_library(SUNDIALS_CVODE sundials_cvode REQUIRED)
  find_library(SUNDIALS_NVECSERIAL sundials_nvecserial REQUIRED)
  find_library(SUNDIALS_SUNMATRIXBAND sundials_sunmatrixband REQUIRED)
  find_library(SUNDIALS_SUNLINSOLBAND sundials_sunlinsolband REQUIRED)
  target_sources(bench_work_precision PRIVATE bench/peers.cpp bench/cvode_session.cpp bench/cvode_events.cpp)
  # Boost 1.74's ublas (rosenbrock4) uses std::allocator::construct, removed in C++20.
  set_source_files_properties(bench/peers.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
  target_compile_definitions(bench_work_precision PRIVATE OPENDRAW_HAVE_PEERS NDEBUG BOOST_UBLAS_NDEBUG)
  target_link_libraries(bench_work_precision PRIVATE Boost::headers ${SUNDIALS_CVODE} ${SUNDIALS_NVECSERIAL}
                        ${SUNDIALS_SUNMATRIXBAND} ${SUNDIALS_SUNLINSOLBAND})
endif()
add_custom_target(bench DEPENDS ${OPENDRAW_BENCHES})

if(OPENDRAW_FUZZ)
  foreach(target scene_loader sweep_loader set_parser png_reader)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE opendraw_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${target} PRIVATE OPENDRAW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()
