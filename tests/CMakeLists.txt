# fiberFoam tests: GoogleTest unit tests of the physics kernels, and the
# short validation cases, all run by ctest.
cmake_minimum_required(VERSION 3.16)
project(fiberFoamTests CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GoogleTest)
enable_testing()

get_filename_component(FIBERFOAM_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
if(NOT FIBERFOAM_PYTHON)
    set(FIBERFOAM_PYTHON /usr/bin/python3)
endif()

# Framework-free kernels, compiled here as they are for the OpenFOAM library
file(GLOB fiberCoreSources ${FIBERFOAM_DIR}/src/fiberCore/*.C)
add_library(fiberCore STATIC ${fiberCoreSources})
target_include_directories(fiberCore PUBLIC ${FIBERFOAM_DIR}/src/fiberCore)
target_link_libraries(fiberCore PUBLIC Eigen3::Eigen)
target_compile_options(fiberCore PRIVATE -Wall -Wextra -Werror)
set_source_files_properties(${fiberCoreSources} PROPERTIES LANGUAGE CXX)

file(GLOB fiberCoreTestSources ${CMAKE_CURRENT_SOURCE_DIR}/fiberCore/*.C)
set_source_files_properties(${fiberCoreTestSources} PROPERTIES LANGUAGE CXX)
add_executable(fiberCoreTests ${fiberCoreTestSources})
target_link_libraries(fiberCoreTests fiberCore GTest::gtest_main)
gtest_discover_tests(fiberCoreTests TEST_PREFIX "unit.")

# The vorticity-vector-potential solver's library, framework-free as well
file(GLOB vorticityPotentialSources
    ${FIBERFOAM_DIR}/src/vorticityPotential/*.C)
add_library(vorticityPotential STATIC ${vorticityPotentialSources})
target_include_directories(vorticityPotential PUBLIC
    ${FIBERFOAM_DIR}/src/vorticityPotential)
target_link_libraries(vorticityPotential PUBLIC Eigen3::Eigen)
target_compile_options(vorticityPotential PRIVATE -Wall -Wextra -Werror)
set_source_files_properties(${vorticityPotentialSources}
    PROPERTIES LANGUAGE CXX)

file(GLOB vorticityPotentialTestSources
    ${CMAKE_CURRENT_SOURCE_DIR}/vorticityPotential/*.C)
set_source_files_properties(${vorticityPotentialTestSources}
    PROPERTIES LANGUAGE CXX)
add_executable(vorticityPotentialTests ${vorticityPotentialTestSources})
target_link_libraries(vorticityPotentialTests vorticityPotential
    GTest::gtest_main)
gtest_discover_tests(vorticityPotentialTests TEST_PREFIX "unit.")

# Validation cases: each Allrun exits non-zero when a tolerance is missed
foreach(case couetteStartup fluidCrossCheck jefferyOrbit pulledFiber
        magneticFiberShear diluteRheology extremes)
    add_test(NAME validation.${case}
             COMMAND ${FIBERFOAM_DIR}/validation/${case}/Allrun)
    set_tests_properties(validation.${case} PROPERTIES
        LABELS validation TIMEOUT 1800)
endforeach()

# What the knobs cost and buy: the suite runs the short version (the full
# table is validation/tradeoffs/Allrun, whose output the README quotes)
add_test(NAME validation.tradeoffs
         COMMAND ${FIBERFOAM_DIR}/validation/tradeoffs/Allrun --short)
set_tests_properties(validation.tradeoffs PROPERTIES
    LABELS validation TIMEOUT 1800)

# The empty shear box against the start-up series, and one fiber's Jeffery
# period: each tutorial checks its tolerances
foreach(name couette jefferyOrbit)
    add_test(NAME tutorial.${name}
             COMMAND bash -c ". ../../../etc/bashrc && ./Allclean && ./Allrun -check"
             WORKING_DIRECTORY ${FIBERFOAM_DIR}/tutorials/fiberFoam/${name})
    set_tests_properties(tutorial.${name} PROPERTIES LABELS tutorial
        TIMEOUT 900)
endforeach()

# The vorticityPotentialFoam tutorial with fiberFoam alongside: its summary
# checks the flux's settling and the difference between the two solvers
add_test(NAME tutorial.forcedBox
         COMMAND bash -c ". ../../../etc/bashrc && ./Allclean && ./Allrun -compare && \"$FIBERFOAM_PYTHON\" ./forcedBoxSummary.py --check"
         WORKING_DIRECTORY ${FIBERFOAM_DIR}/tutorials/vorticityPotentialFoam/forcedBox)
set_tests_properties(tutorial.forcedBox PROPERTIES LABELS tutorial TIMEOUT 900)

# The main job: the field on and off, both runs at once; its summary checks
# that chains form, the field thickens the suspension and the walls measure
# the bulk's viscosity
add_test(NAME tutorial.magnetorheology
         COMMAND bash -c ". ../../../etc/bashrc && ./Allclean && ./Allrun -check"
         WORKING_DIRECTORY ${FIBERFOAM_DIR}/tutorials/fiberFoam/magnetorheology)
set_tests_properties(tutorial.magnetorheology PROPERTIES LABELS tutorial
    TIMEOUT 900)

# The models' per-fiber values by place and their stop on a value the
# update did not set (tests/fiberCloud, built by Allwmake)
add_test(NAME unit.localFiberValues
         COMMAND bash -c ". ${FIBERFOAM_DIR}/etc/bashrc && localFiberValuesTest")
set_tests_properties(unit.localFiberValues PROPERTIES TIMEOUT 60)

# OpenFOAM-level tests (tests/cases): each script runs a solver on a case
# (tests/cases/fiberBox for the fiber cloud) and asserts physics, exact
# agreement or a refusal with its reason
foreach(test parallel restart continuation couplingBalance heldFibers orbitDrift
        badInput randomPlacement contacts magneticChains vorticityPotential
        plainFluid stressletCoupling wallConstraint boxFlowMap sampling halo)
    add_test(NAME case.${test}
             COMMAND ${FIBERFOAM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cases/${test}.py)
    set_tests_properties(case.${test} PROPERTIES LABELS case TIMEOUT 900)
endforeach()
