# expect(NAME CODE PATTERN ARGS...): runs ${SURVPLAN} ARGS, checks its exit code (CODE may be a pattern: "[01]") and that stdout + stderr match
# PATTERN. Shared by the command-line tests.
function(expect name code pattern)
  execute_process(COMMAND ${SURVPLAN} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(all "${out}${err}")
  if(NOT rc MATCHES "^(${code})$")
    message(SEND_ERROR "${name}: exit code ${rc}, expected ${code}\n${all}")
  elseif(NOT all MATCHES "${pattern}")
    message(SEND_ERROR "${name}: output does not match '${pattern}':\n${all}")
  else()
    message(STATUS "ok: ${name}")
  endif()
endfunction()
