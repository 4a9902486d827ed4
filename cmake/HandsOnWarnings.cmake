# handson_target_defaults(<target>): warnings (errors in CI), sanitizers when asked for.
function(handson_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wold-style-cast -Wnon-virtual-dtor
    -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
  if(HANDSON_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HANDSON_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # Under ASan, Eigen stops trusting malloc's 16-byte alignment and frees with its own
    # scheme, while Debian's PCL (built without ASan) allocates with plain malloc: memory that
    # crosses between them would be freed wrongly. Keep our code on the libraries' scheme.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endfunction()
