# Writes the version header (src/core/version.hpp.in -> OUT) with the commit of the source tree
# as it is when the build runs, not when it was configured, so that every run file names the
# commit it was built from; "-dirty" when tracked files differ from that commit. configure_file
# leaves OUT untouched when its text is unchanged, so nothing recompiles without a change.
# Included by CMakeLists.txt at configure time and run with `cmake -P` before every build.
# Needs: IN, OUT, PROJECT_VERSION, CMAKE_CXX_COMPILER_ID, CMAKE_CXX_COMPILER_VERSION, and
# CMAKE_SOURCE_DIR (in script mode: the working directory, the source tree).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE CONEPEN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE conepen_git_rc ERROR_QUIET)
if(NOT conepen_git_rc EQUAL 0 OR NOT CONEPEN_GIT_COMMIT)
  set(CONEPEN_GIT_COMMIT "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE conepen_git_changes
                  ERROR_QUIET)
  if(conepen_git_changes)
    string(APPEND CONEPEN_GIT_COMMIT "-dirty")
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
