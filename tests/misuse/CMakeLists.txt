# Trust under misuse (issue 16): outputs that are FIFOs or devices,
# planted links at temporary names, fmt on modes, links and hard links,
# inputs and user files never overwritten, blockc test with any model
# name and compiler command, signals, full standard output, a missing
# output directory, a CMake NAME that is not the diagram's.  Each
# NAME.sh says what it checks (docs/hardening.md, "Misuse").
foreach(t special_files temporaries fmt_files inputs test_build signals
        stdout outdir cmake_name)
  add_test(NAME misuse_${t}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:blockc>
            ${PROJECT_SOURCE_DIR})
endforeach()
# the signals arrive while the model runs: no other test competing
set_tests_properties(misuse_signals PROPERTIES RUN_SERIAL TRUE)
