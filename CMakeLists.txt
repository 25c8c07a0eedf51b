cmake_minimum_required(VERSION 3.20)
project(pitchx VERSION 0.1.0 LANGUAGES C
  DESCRIPTION "Cross-validation harness for a tracked vehicle's suspension station: the paper's 2-DOF pitch model against the same station in ODE"
  HOMEPAGE_URL "https://github.com/pitchx/pitchx")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PITCHX_WERROR "Treat warnings as errors" OFF)
option(PITCHX_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(PITCHX_FUZZ "Build libFuzzer targets (clang only)" OFF)
# CTest's standard switch: -DBUILD_TESTING=OFF builds no test and does not look for cmocka.
# Inside a parent project (add_subdirectory(pitchx)) pitchx's tests are off unless
# -DPITCHX_TESTS=ON, whatever the parent's BUILD_TESTING.
if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  set(PITCHX_TESTS ${BUILD_TESTING})
else()
  option(PITCHX_TESTS "Build pitchx's own tests inside a parent project" OFF)
endif()

# warnings and definitions for pitchx's own targets only (a parent project keeps its own)
set(PITCHX_C_OPTIONS -Wall -Wextra -Wpedantic
  # snprintf into fixed buffers truncates on purpose (messages, table cells); gcc's guess at
  # that is not a defect
  $<$<C_COMPILER_ID:GNU>:-Wno-format-truncation>
  $<$<BOOL:${PITCHX_WERROR}>:-Werror>)
if(PITCHX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(${PITCHX_C_OPTIONS})
# POSIX (fork, rename, fsync, clock_gettime) on top of C11
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)

# the dependencies, found the same way by cmake/pitchxConfig.cmake.in for consumers
find_package(PkgConfig REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED CONFIG
  COMPONENTS cvode arkode kinsol nvecserial sunmatrixdense sunlinsoldense)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# MuJoCo 2.2 (Debian's libmujoco-dev): its package config finds OpenGL and the qhull headers, so
# libgl-dev and libqhull-dev must be installed too (scripts/install-deps)
find_package(mujoco 2.2 REQUIRED CONFIG)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
find_library(LAPACKE_LIB lapacke REQUIRED)
find_library(MATH_LIB m REQUIRED)
if(PITCHX_TESTS)
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
endif()

set(PITCHX_VERSION "${PROJECT_VERSION}")
# the git commit in `pitchx --version` and every report: read at every build, not only when
# cmake configures (cmake/git_version.cmake writes generated/pitchx_git.h for core/status.c)
set(PITCHX_GIT_HEADER ${CMAKE_BINARY_DIR}/generated/pitchx_git.h)
add_custom_target(pitchx_git_version ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PITCHX_GIT_HEADER}
    -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${PITCHX_GIT_HEADER} VERBATIM)

include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/pitchx_module.cmake)

# The modules, in dependency order: each is one static library pitchx_<dir> with one public
# header (installed under include/pitchx/). Adding a module is one line here plus its folder
# with a CMakeLists.txt calling pitchx_module().
set(PITCHX_MODULES
  core       # status codes, errors, atomic output, run statistics, paths, interrupts
  config     # the parameter set and the INI reader
  terrain    # the base excitation both models read
  vehicle    # the constitutive laws (tyre, torsion bar and damper), written once for every engine
  trace      # the rows every engine emits: the columns of a vehicle, the one-station trace
  analytic   # the paper's equations (SUNDIALS, KINSOL, LAPACKE)
  mbd        # the same station as rigid bodies in ODE
  mujoco     # the same station in generalized coordinates in MuJoCo
  models     # every engine as a versioned table of operations, and the registry of them
  compare    # two traces in time and frequency, with a verdict
  ride       # ISO 2631-1 weightings, absorbed power, shock: ride metrics of a trace
  reports    # writers: JSON, JUnit, Markdown, HTML, CSV, plots
  pages      # the report contents: the run's result type, its sentences, figures and pages
  run        # the pipeline: settle, every model, compare
  speed      # the ride-limiting-speed search of `pitchx ride`
  study      # the solver-difference study
  sweep      # sweep designs (grid, lhs, morris), sensitivity, shards, Slurm batch scripts
)
foreach(dir ${PITCHX_MODULES})
  add_subdirectory(${dir})
endforeach()
add_subdirectory(cli)

if(PITCHX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PROJECT_IS_TOP_LEVEL)
  add_subdirectory(bench)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/pitchx_install.cmake)
