# membrane_sanitize(<target>): compile and link <target> with the sanitizers in
# MEMBRANE_SANITIZE (e.g. "address,undefined"); no-op when it is empty.
function(membrane_sanitize target)
  if(MEMBRANE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${MEMBRANE_SANITIZE}
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${MEMBRANE_SANITIZE})
  endif()
endfunction()
