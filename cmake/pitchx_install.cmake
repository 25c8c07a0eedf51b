# cmake --install: the module libraries, their public headers under include/pitchx/, a
# pkg-config file, a CMake package (find_package(pitchx) -> pitchx::pitchx) and the pitchx
# executable. Two components: `runtime` (bin/pitchx, README, LICENSE) and `dev` (the static
# libraries, headers, pitchx.pc, the CMake package). cpack -G DEB packs them as two packages,
# `pitchx` and `libpitchx-dev`; a plain `cmake --install` installs both.
get_property(pitchx_libs GLOBAL PROPERTY PITCHX_LIBRARIES)
get_property(pitchx_headers GLOBAL PROPERTY PITCHX_PUBLIC_HEADERS)

# pitchx::pitchx: every module at once
configure_file(${PROJECT_SOURCE_DIR}/cmake/pitchx.h ${PROJECT_BINARY_DIR}/include/pitchx/pitchx.h COPYONLY)
add_library(pitchx_all INTERFACE)
add_library(pitchx::pitchx ALIAS pitchx_all)
target_link_libraries(pitchx_all INTERFACE ${pitchx_libs})
set_target_properties(pitchx_all PROPERTIES EXPORT_NAME pitchx)

install(TARGETS ${pitchx_libs} pitchx_all EXPORT pitchxTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${pitchx_headers} ${PROJECT_SOURCE_DIR}/cmake/pitchx.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pitchx COMPONENT dev)
install(TARGETS pitchx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
# Debian wants the licence in every package: libpitchx-dev carries its own copy
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE
  DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/libpitchx-dev COMPONENT dev)

include(CMakePackageConfigHelpers)
set(pitchx_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/pitchx)
install(EXPORT pitchxTargets NAMESPACE pitchx:: DESTINATION ${pitchx_cmakedir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pitchxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pitchxConfig.cmake INSTALL_DESTINATION ${pitchx_cmakedir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pitchxConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pitchxConfig.cmake
  ${PROJECT_BINARY_DIR}/pitchxConfigVersion.cmake DESTINATION ${pitchx_cmakedir} COMPONENT dev)

# pitchx.pc: static libraries, so every library and dependency is in Libs (dependents first)
set(pc_libs "")
list(REVERSE pitchx_libs)
foreach(l ${pitchx_libs})
  string(APPEND pc_libs " -l${l}")
endforeach()
file(RELATIVE_PATH pc_up /x/${CMAKE_INSTALL_LIBDIR}/pkgconfig /x)
configure_file(${PROJECT_SOURCE_DIR}/cmake/pitchx.pc.in ${PROJECT_BINARY_DIR}/pitchx.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pitchx.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT dev)

# cpack -G DEB: two packages, named as Debian names a program and its library's development
# files (top level only: a parent project keeps its own CPack settings).
#  - pitchx: bin/pitchx. Its Depends are derived by dpkg-shlibdeps (package dpkg-dev) from the
#    libraries the executable really links (SUNDIALS, ODE, FFTW, LAPACKE, PLplot, and Open MPI
#    when it was built with --mpi), never written by hand; scripts/ci-install-check checks them
#    against ldd.
#  - libpitchx-dev: the static libraries, headers, pitchx.pc and the CMake package. A consumer
#    links SUNDIALS, ODE, FFTW, LAPACKE and PLplot itself, so it depends on their -dev packages
#    (the ones pitchxConfig.cmake and pitchx.pc look up), not on the pitchx executable.
if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()
set(PITCHX_MAINTAINER "The pitchx maintainers <maintainers@pitchx.org>" CACHE STRING
  "The .deb packages' Maintainer field: Name <address>")
set(CPACK_PACKAGE_NAME pitchx)
set(CPACK_PACKAGE_VENDOR "the pitchx authors")
set(CPACK_PACKAGE_CONTACT "${PITCHX_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${PITCHX_MAINTAINER}")
set(CPACK_PACKAGE_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# the Debian synopsis (first line of both packages' Description); the bodies follow per package
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "cross-validation of a tracked-vehicle suspension station model")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${PROJECT_DESCRIPTION}.
This package is the pitchx command: paper, run, compare, simulate, ride, study, sweep,
equilibrium, modes and terrain.")
set(CPACK_COMPONENT_DEV_DESCRIPTION "${PROJECT_DESCRIPTION}.
This package holds the development files: pitchx's modules as static C libraries, their
public headers (include/pitchx/), the pkg-config file pitchx.pc and the CMake package
(find_package(pitchx) gives pitchx::pitchx).")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME pitchx)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libpitchx-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "libsundials-dev (>= 6.4), libode-dev, libmujoco-dev (>= 2.2), libgl-dev, libqhull-dev, libfftw3-dev, liblapacke-dev, libplplot-dev, pkgconf | pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "pitchx (= ${PROJECT_VERSION})")
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/cmake/pitchx_cpack.cmake)
include(CPack)
