pitchx_module(core DEPS m DEFINES PITCHX_VERSION="${PITCHX_VERSION}")
# PITCHX_GIT comes from a header made at every build (cmake/git_version.cmake)
add_dependencies(pitchx_core pitchx_git_version)
target_include_directories(pitchx_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
