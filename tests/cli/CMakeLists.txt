if(TARGET pitchx)
  pitchx_test(cli_pitchx SOURCES test_cli.c LIBS pitchx_config)
  target_compile_definitions(cli_pitchx PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>")
  add_dependencies(cli_pitchx pitchx)
  pitchx_test(cli_args SOURCES test_args.c LIBS pitchx_cli)
endif()

# `pitchx compare` runs no model: its code (cmd_compare.c, args.c) links against pages/ and
# what it uses, without run/ (the pipeline); the link fails if it needs run/ again, and the
# test checks the binary writes what pitchx compare writes
add_executable(cli_compare_only compare_only_main.c ${PROJECT_SOURCE_DIR}/cli/cmd_compare.c
  ${PROJECT_SOURCE_DIR}/cli/args.c)
target_include_directories(cli_compare_only PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(cli_compare_only PRIVATE pitchx_pages)
if(TARGET pitchx)
  add_test(NAME cli_compare_without_run COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compare_without_run.sh
    $<TARGET_FILE:pitchx> $<TARGET_FILE:cli_compare_only> ${CMAKE_CURRENT_BINARY_DIR}/compare_without_run)
endif()
