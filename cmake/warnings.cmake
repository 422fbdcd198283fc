# Warnings for crspline's own tests, examples and benchmarks, never for its
# consumers: the library target carries no flags.

function(crspline_target_warnings target)
  if(MSVC)
    set(flags /W4 /permissive-)
    if(CRSPLINE_WARNINGS_AS_ERRORS)
      list(APPEND flags /WX)
    endif()
  else()
    set(flags
        -Wall
        -Wextra
        -Wpedantic
        # Narrowing between float, double and the index types is where
        # interpolation code loses precision silently.
        -Wconversion
        -Wsign-conversion
        -Wshadow
        -Wold-style-cast
        -Wnon-virtual-dtor
        -Woverloaded-virtual
        -Wdouble-promotion)
    if(CRSPLINE_WARNINGS_AS_ERRORS)
      list(APPEND flags -Werror)
    endif()
  endif()
  target_compile_options(${target} PRIVATE ${flags})
endfunction()
