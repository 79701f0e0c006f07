# Test suites: every tests/<suite>/*_test.cpp goes into one GoogleTest executable per suite,
# linked against the library it tests; each TEST becomes a ctest entry. Slow scenario tests
# carry "Slow" in their name and get the ctest label `slow`.
include(GoogleTest)

function(conepen_test_suite suite)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${suite}_tests ${srcs})
  target_link_libraries(${suite}_tests PRIVATE ${ARGN} GTest::gtest_main GTest::gmock
                                               conepen_warnings)
  target_include_directories(${suite}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${suite}_tests PRIVATE
    CONEPEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CONEPEN_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${suite}_tests DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "DISPLAY=;OMP_WAIT_POLICY=PASSIVE")
endfunction()

# Label every discovered test whose name contains "Slow" as `slow` (ctest -LE slow skips them)
# and give it a high COST, so that a build without ctest's timing file (a fresh clone) starts
# the slow tests first instead of leaving one of them to run alone at the end.
function(conepen_label_slow_tests)
  # Runs in ctest after the suites' discovered tests are read; gtest_discover_tests leaves each
  # suite's test names in <suite>_tests_TESTS (the DIRECTORY property TESTS is empty there).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/label_slow.cmake [=[
get_cmake_property(suite_lists VARIABLES)
list(FILTER suite_lists INCLUDE REGEX "_tests_TESTS$")
foreach(suite IN LISTS suite_lists)
  foreach(t IN LISTS ${suite})
    if(t MATCHES "Slow")
      set_tests_properties(${t} PROPERTIES LABELS slow COST 100)
    endif()
  endforeach()
endforeach()
]=])
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/label_slow.cmake)
endfunction()

conepen_test_suite(core conepen_core)
conepen_test_suite(dem conepen_dem)
conepen_test_suite(io conepen_io)
conepen_test_suite(models conepen_models)
if(TARGET conepen_analysis)
  conepen_test_suite(analysis conepen_analysis conepen_io conepen_models)
endif()
if(TARGET conepen_render)
  conepen_test_suite(render conepen_render conepen_io)
endif()
conepen_test_suite(scenario conepen_dem conepen_models conepen_io)
conepen_test_suite(study conepen_study)
conepen_test_suite(app conepen_study)
if(TARGET app_tests)
  add_dependencies(app_tests conepen)
  target_compile_definitions(app_tests PRIVATE CONEPEN_EXE="$<TARGET_FILE:conepen>"
                                               CONEPEN_CMAKE="${CMAKE_COMMAND}")
  # VTK's XDMF 3 reader for XdmfInParaView.*: Debian's VTK has none, ParaView's has (Debian
  # paraview-dev). A program of its own against ParaView's VTK, so that the two VTK builds
  # never meet in one executable. Without it the test fails and says what to install.
  find_path(CONEPEN_PV_INCLUDE vtkXdmf3Reader.h PATH_SUFFIXES paraview-5.11)
  set(pv_libs IOXdmf3 CommonExecutionModel CommonDataModel CommonCore sys)
  set(pv_found ${CONEPEN_PV_INCLUDE})
  foreach(lib IN LISTS pv_libs)
    find_library(CONEPEN_PV_${lib} vtk${lib}-pv5.11)
    list(APPEND pv_link ${CONEPEN_PV_${lib}})
    if(NOT CONEPEN_PV_${lib})
      set(pv_found "")
    endif()
  endforeach()
  if(pv_found)
    add_executable(read_xdmf app/xdmf_reader/read_xdmf.cpp)
    target_include_directories(read_xdmf SYSTEM PRIVATE ${CONEPEN_PV_INCLUDE})
    target_link_libraries(read_xdmf PRIVATE ${pv_link})
    add_dependencies(app_tests read_xdmf)
    target_compile_definitions(app_tests PRIVATE CONEPEN_READ_XDMF="$<TARGET_FILE:read_xdmf>")
  else()
    target_compile_definitions(app_tests PRIVATE CONEPEN_READ_XDMF="")
  endif()
endif()

# The house layout (tests/style/check_style.sh): clang-format and 100 columns.
find_program(BASH_FOR_STYLE bash REQUIRED)
add_test(NAME Style.ClangFormat
         COMMAND ${BASH_FOR_STYLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_style.sh
                 ${CMAKE_SOURCE_DIR} format)
add_test(NAME Style.LineLength
         COMMAND ${BASH_FOR_STYLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_style.sh
                 ${CMAKE_SOURCE_DIR} length)
set_tests_properties(Style.ClangFormat Style.LineLength PROPERTIES LABELS style)

# The contact loops compile to SIMD code in every variant (a scalar loop gives the same bits, so
# only this notices): GCC's own report for the build's compile command.
find_program(PYTHON_FOR_CHECKS NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Build.ContactLoopsAreVectorised
         COMMAND ${PYTHON_FOR_CHECKS} ${CMAKE_CURRENT_SOURCE_DIR}/dem/contact_lanes_vectorised.py
                 ${CMAKE_BINARY_DIR})

foreach(extra reports fuzz reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${extra}/CMakeLists.txt)
    add_subdirectory(${extra})
  endif()
endforeach()
conepen_label_slow_tests()
