# Tests of the scripts that regenerate data/reference (Python, Debian's interpreter with
# numpy and h5py): the parts that turn a study's log and a bed's size into the stored figures.
add_test(NAME Reference.PaperPushLog
         COMMAND ${PYTHON_FOR_CHECKS} ${CMAKE_CURRENT_SOURCE_DIR}/paper_push_test.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(Reference.PaperPushLog PROPERTIES
  LABELS reference
  TIMEOUT 120
  ENVIRONMENT "CONEPEN_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
