# Installs the built project into a scratch prefix, builds examples/custom_node against it with
# find_package(servotree), and runs the example tree with the resulting plugin.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "step failed: ${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
run_step(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix} --component Unspecified)
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/custom_node -B ${WORK_DIR}/build
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step(${prefix}/bin/servotree run ${SOURCE_DIR}/examples/custom_node/count.xml
         --plugin ${WORK_DIR}/build/libcustom_nodes.so --print-blackboard)
if(NOT step_output MATCHES "status: SUCCESS\n\\{\"n\":4\\}")
  message(FATAL_ERROR "unexpected output of the installed servotree with the out-of-tree plugin:\n${step_output}")
endif()
