# One CTest test per file, each a unittest run of the built module beside the built CLI. In the sanitizer
# build the module carries ASan and UBSan, which must be the first libraries the interpreter loads;
# leak checking is off there because CPython keeps its interned objects to the end of the process.
set(python_environment
  "PYTHONPATH=$<TARGET_FILE_DIR:vacuumatics_python>:${CMAKE_CURRENT_SOURCE_DIR}"
  "VACUUMATICS_CLI=$<TARGET_FILE:vacuumatics>"
  "VACUUMATICS_DATA=${PROJECT_SOURCE_DIR}/data"
  "VACUUMATICS_EXAMPLES=${PROJECT_SOURCE_DIR}/examples"
  "PYTHONDONTWRITEBYTECODE=1")
if(VACUUMATICS_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # clang's shared ASan runtime carries UBSan's handlers too.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so OUTPUT_VARIABLE asan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan}" "ASAN_OPTIONS=detect_leaks=0")
  else()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan} ${ubsan}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
foreach(name calc skin_packing simulate_verify example)
  add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${python_environment}" TIMEOUT 300)
endforeach()
