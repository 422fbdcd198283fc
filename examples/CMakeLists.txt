# Example programs: one .cpp each, built by default and run by ctest.

set(CRSPLINE_EXAMPLES keyframe_camera)

foreach(example IN LISTS CRSPLINE_EXAMPLES)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE crspline::crspline)
  crspline_target_warnings(${example})
endforeach()

if(CRSPLINE_BUILD_TESTS)
  add_test(NAME example_keyframe_camera COMMAND keyframe_camera)
  set_tests_properties(example_keyframe_camera PROPERTIES PASS_REGULAR_EXPRESSION
                                                          "^time,x,y,z,vx,vy,vz,speed")
  add_test(NAME example_keyframe_camera_svg COMMAND keyframe_camera --svg)
  set_tests_properties(example_keyframe_camera_svg PROPERTIES PASS_REGULAR_EXPRESSION "</svg>")
  add_test(NAME example_keyframe_camera_bad_argument COMMAND keyframe_camera --nope)
  set_tests_properties(example_keyframe_camera_bad_argument PROPERTIES WILL_FAIL TRUE)
endif()
