# SPDX-License-Identifier: MIT
# Checks that the train.json FILE of a run with --priority 0.6 --priority-beta 0.5 records both
# in its settings.
cmake_minimum_required(VERSION 3.19)
file(READ "${FILE}" text)
foreach(pair IN ITEMS "priority=0.6" "priority_beta=0.5")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 key)
  list(GET pair 1 expected)
  string(JSON value ERROR_VARIABLE error GET "${text}" settings ${key})
  if(error)
    message(FATAL_ERROR "${FILE}: ${error}")
  elseif(NOT value EQUAL expected)
    message(FATAL_ERROR "${FILE}: settings.${key} is ${value}, expected ${expected}")
  endif()
endforeach()
