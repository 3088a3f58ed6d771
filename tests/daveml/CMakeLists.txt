# DAVE-ML (AIAA S-119) models: NASA's F-16 and the sphere and brick
# models of its 6DoF check cases, in ../shared/nasa-checkcases beside the
# project (NASA's files, unmodified; CI has them at the same place).
# Every staticShot of their check data runs through the generated code,
# each output within the shot's own tolerance; the expected values and
# tolerances are read from NASA's file by dmlcheck (libxml2, not blockc's
# reader).  Each file both as a diagram's DaveML block and as the diagram
# `blockc import-dml` writes.  A file without check data must still
# compile and run; F16_control.shots.xml and F16_gnc.shots.xml give
# F16_control.dml and F16_gnc.dml check data of our own
# (make_control_shots.py: the law as NASA's README states it).
# docs/daveml.md has the table.
pkg_check_modules(DML_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
add_executable(dmlcheck dmlcheck.c)
target_link_libraries(dmlcheck PRIVATE PkgConfig::DML_LIBXML2 m)

set(_dml ${CMAKE_CURRENT_SOURCE_DIR})
set(_nasa ${PROJECT_SOURCE_DIR}/../shared/nasa-checkcases)
foreach(f F16/F16_aero F16/F16_prop F16/F16_inertia F16/F16_control
        F16/F16_gnc models/brick_aero models/brick_inertia
        models/cannonball_aero models/cannonball_inertia)
  get_filename_component(m ${f} NAME)
  foreach(mode block import)
    add_test(NAME daveml_shots_${m}_${mode}
      COMMAND sh ${_dml}/shots.sh $<TARGET_FILE:blockc>
              $<TARGET_FILE:dmlcheck> ${_nasa}/${f}.dml ${m} ${mode})
    set_tests_properties(daveml_shots_${m}_${mode} PROPERTIES
      SKIP_RETURN_CODE 77)
  endforeach()
endforeach()

# NASA's internalValues too (every variable of every shot that lists
# them: aero 16 shots, prop 3), through import-dml --internal; NASA gives
# them no tolerance, so dmlcheck's INTERNAL_TOL (1e-9 absolute) is used.
foreach(m F16_aero F16_prop)
  add_test(NAME daveml_internal_${m}
    COMMAND sh ${_dml}/shots.sh $<TARGET_FILE:blockc>
            $<TARGET_FILE:dmlcheck> ${_nasa}/F16/${m}.dml ${m} internal)
  set_tests_properties(daveml_internal_${m} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# The rest of what blockc supports (every MathML operator, relational
# and logical operators, piecewise, csymbol atan2, min/max limits, each
# interpolation and extrapolation, griddedTableRef, the simple 1-D
# function, initialValue): coverage.dml, whose check data
# make_coverage.py computes in plain Python, independently of blockc.
foreach(mode block import)
  add_test(NAME daveml_shots_coverage_${mode}
    COMMAND sh ${_dml}/shots.sh $<TARGET_FILE:blockc>
            $<TARGET_FILE:dmlcheck> ${_dml}/coverage.dml coverage ${mode})
endforeach()

# Refusals: unsupported elements, broken references, cycles, a bad table,
# malformed and hostile files: file:line: error, exit 1, nothing written.
add_test(NAME daveml_errors
  COMMAND sh ${_dml}/errors.sh $<TARGET_FILE:blockc> ${_dml})

# import-dml's diagram is canonical (blockc fmt --check) and the same
# bytes on every run, and so is the C of a DaveML block's diagram.
add_test(NAME daveml_import_canonical
  COMMAND sh ${_dml}/canonical.sh $<TARGET_FILE:blockc> ${_nasa})
set_tests_properties(daveml_import_canonical PROPERTIES SKIP_RETURN_CODE 77)
