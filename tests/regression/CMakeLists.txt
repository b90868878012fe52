# Regression tests: tutorials run in the build tree, judged by their own validation
# scripts, which exit non-zero when a required figure is out of tolerance.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

function(meniscus_tutorial_test name tutorial)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${CMAKE_SOURCE_DIR}/tutorials/${tutorial}
            ${CMAKE_CURRENT_BINARY_DIR}/${name} ${CMAKE_BINARY_DIR}/bin ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS regression TIMEOUT 2400)
endfunction()

# The tests are the `reduced` lines of tutorials/Alltest.cases (one list for ctest and for
# tutorials/Alltest; the reasons for each test are written there).
set(cases ${CMAKE_SOURCE_DIR}/tutorials/Alltest.cases)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cases})
file(STRINGS ${cases} lines REGEX "^reduced ")
foreach(line IN LISTS lines)
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words suite name tutorial)
  list(TRANSFORM words REPLACE "^@WORK@" "${CMAKE_CURRENT_BINARY_DIR}")
  meniscus_tutorial_test(${name} ${tutorial} ${words})
  string(REGEX MATCHALL "@WORK@/[A-Za-z0-9_]+" references "${line}")
  foreach(reference IN LISTS references)
    string(REPLACE "@WORK@/" "" dependency "${reference}")
    set_tests_properties(${name} PROPERTIES DEPENDS ${dependency})
  endforeach()
endforeach()

# oscillatingDroplet2D's period and decay estimators on synthetic damped and growing sines
# (validate -selfTest: the period within 1e-4, the rate within 1e-3; doc/validation.md,
# session 9). No run needed.
add_test(NAME oscillatingDroplet2D_validateSelfTest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tutorials/surfaceTension/oscillatingDroplet2D/validate -selfTest)
set_tests_properties(oscillatingDroplet2D_validateSelfTest PROPERTIES LABELS unit
  ENVIRONMENT MENISCUS_ETC=${CMAKE_SOURCE_DIR}/etc)

# The mechanical pressure of the drops' validate scripts (etc/python/mechanicalPressure.py):
# the pair virials on lattices whose answers are known (corrected: p to 1e-12; uncorrected:
# the 2D lattice moment 0.9739; the cohesion's continuum virial within 3%; the viscous
# virial's sign). No run needed.
add_test(NAME mechanicalPressure_selfTest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/etc/python/mechanicalPressure.py -selfTest)
set_tests_properties(mechanicalPressure_selfTest PROPERTIES LABELS unit)
