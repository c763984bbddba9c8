# Fails when the task-node library depends on the simulation (docs/architecture.md, "The task
# layer": a node sees only what a real robot sees, so nodes/ never links sim/). Run by CTest as
#   cmake -DLIBRARY=<libservotree_nodes.so> -DNM=<nm> -DREADELF=<readelf> -DLINKED="a|b|c" -P check_no_sim.cmake
# Three independent looks, because each alone can miss a case:
# - LINKED, the targets servotree_nodes links with, followed transitively at configure time:
#   catches a target_link_libraries(... servotree_sim) even if no sim code gets used yet;
# - the library's NEEDED entries: catches a shared libservotree_sim however it got linked;
# - its symbols, defined and undefined (nm -C and nm -C -D): servotree_sim is a static library,
#   so sim code that was linked in, or inline sim code from an included sim header, shows up as
#   servotree::sim:: symbols and nowhere else.
foreach(var LIBRARY NM READELF)
  if(NOT ${var})
    message(FATAL_ERROR "check_no_sim: ${var} not given")
  endif()
endforeach()
if(NOT EXISTS "${LIBRARY}")
  message(FATAL_ERROR "check_no_sim: ${LIBRARY} does not exist (build servotree_nodes first)")
endif()

string(REPLACE "|" ";" linked "${LINKED}")
foreach(target IN LISTS linked)
  if(target MATCHES "servotree_sim|servotree::sim")
    message(FATAL_ERROR "servotree_nodes links the simulation: its link dependencies are ${LINKED}")
  endif()
endforeach()

execute_process(COMMAND "${READELF}" -d "${LIBRARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_no_sim: ${READELF} -d ${LIBRARY} failed")
endif()
if(dynamic MATCHES "servotree_sim")
  message(FATAL_ERROR "servotree_nodes needs a simulation library at run time:\n${dynamic}")
endif()

set(found "")
foreach(args "-C" "-C;-D")
  execute_process(COMMAND "${NM}" ${args} "${LIBRARY}" OUTPUT_VARIABLE symbols ERROR_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 AND NOT args STREQUAL "-C")
    message(FATAL_ERROR "check_no_sim: ${NM} ${args} ${LIBRARY} failed")
  endif()
  string(REGEX MATCHALL "[^\n]*servotree::sim::[^\n]*" hits "${symbols}")
  list(APPEND found ${hits})
endforeach()
if(found)
  list(REMOVE_DUPLICATES found)
  list(LENGTH found count)
  list(SUBLIST found 0 10 shown)
  string(REPLACE ";" "\n" shown "${shown}")
  message(FATAL_ERROR "servotree_nodes holds or calls ${count} simulation symbols, e.g.\n${shown}")
endif()
message(STATUS "servotree_nodes: no simulation in its link dependencies (${LINKED}), NEEDED entries or symbols")
