# Writes `content` to `path` only when it differs from what is there: a generated source keeps
# its timestamp across configure runs, so nothing that includes it is rebuilt for nothing.
function(write_if_changed path content)
  set(old "")
  if(EXISTS ${path})
    file(READ ${path} old)
  endif()
  if(NOT old STREQUAL content)
    file(WRITE ${path} "${content}")
  endif()
endfunction()
