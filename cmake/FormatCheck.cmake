# cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P FormatCheck.cmake
# Fails, listing the files, when any C++ source differs from what .clang-format makes of it.
file(GLOB_RECURSE sources
  ${SOURCE_DIR}/core/*.h ${SOURCE_DIR}/core/*.cpp
  ${SOURCE_DIR}/devices/*.h ${SOURCE_DIR}/devices/*.cpp
  ${SOURCE_DIR}/scenes/*.h ${SOURCE_DIR}/scenes/*.cpp
  ${SOURCE_DIR}/app/*.h ${SOURCE_DIR}/app/*.cpp
  ${SOURCE_DIR}/tests/*.h ${SOURCE_DIR}/tests/*.cpp
  ${SOURCE_DIR}/bench/*.h ${SOURCE_DIR}/bench/*.cpp)
# not ours: the npm packages of the tests' LRS (tests/lrs/node_modules)
list(FILTER sources EXCLUDE REGEX "/node_modules/")
set(bad "")
foreach(f IN LISTS sources)
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND bad ${f})
  endif()
endforeach()
if(bad)
  list(JOIN bad "\n  " listing)
  message(FATAL_ERROR "not formatted with .clang-format (run scripts/format.sh):\n  ${listing}")
endif()
list(LENGTH sources n)
message(STATUS "${n} files follow .clang-format")
