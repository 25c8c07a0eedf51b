# CPack's project config file (CPACK_PROJECT_CONFIG_FILE), read by cpack for each generator.
# The pitchx package's Depends come from dpkg-shlibdeps; without it CPack would write the package
# with no Depends at all, which installs and then does not start. Refuse that instead.
if(CPACK_GENERATOR STREQUAL "DEB")
  find_program(PITCHX_DPKG_SHLIBDEPS dpkg-shlibdeps)
  if(NOT PITCHX_DPKG_SHLIBDEPS)
    message(FATAL_ERROR "cpack -G DEB: dpkg-shlibdeps not found; it derives the pitchx package's "
      "Depends from the libraries bin/pitchx links. Install dpkg-dev (scripts/install-deps does).")
  endif()
endif()
