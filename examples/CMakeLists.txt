# Example programs: one .cpp each, built by default and run by ctest.

set(CRSPLINE_EXAMPLES animation_channels camera_rail clip_player fit_points keyframe_camera
                      racing_line resample_points svg_curves)

foreach(example IN LISTS CRSPLINE_EXAMPLES)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE crspline::crspline)
  crspline_target_warnings(${example})
endforeach()

# clip_player reads .glb and .gltf files when tinygltf is there; built-in data otherwise.
find_package(TinyGLTF CONFIG QUIET)
if(TinyGLTF_FOUND)
  target_link_libraries(clip_player PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(clip_player PRIVATE CRSPLINE_EXAMPLE_TINYGLTF=1)
endif()

if(NOT CRSPLINE_BUILD_TESTS)
  return()
endif()

# run_example.cmake runs one program and checks its exit code, and the
# text its output or its error must contain.
function(crspline_example_test name)
  cmake_parse_arguments(arg "" "EXIT;EXPECT;STDIN" "COMMAND" ${ARGN})
  add_test(
    NAME example_${name}
    COMMAND
      ${CMAKE_COMMAND} "-DCOMMAND=${arg_COMMAND}" "-DEXIT=${arg_EXIT}" "-DEXPECT=${arg_EXPECT}"
      "-DSTDIN=${arg_STDIN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
endfunction()

set(data ${CMAKE_CURRENT_SOURCE_DIR}/testdata)

crspline_example_test(keyframe_camera COMMAND $<TARGET_FILE:keyframe_camera> EXIT 0
                      EXPECT "^time,x,y,z,vx,vy,vz,speed\n0.0000,")
crspline_example_test(keyframe_camera_svg COMMAND $<TARGET_FILE:keyframe_camera> --svg EXIT 0
                      EXPECT "<polyline")
crspline_example_test(keyframe_camera_bad_argument COMMAND $<TARGET_FILE:keyframe_camera> --nope
                      EXIT 2 EXPECT "unknown argument '--nope'")

crspline_example_test(animation_channels COMMAND $<TARGET_FILE:animation_channels> -o
                      ${CMAKE_CURRENT_BINARY_DIR}/animation_channels.svg EXIT 0 EXPECT "^$")
crspline_example_test(animation_channels_stdout COMMAND $<TARGET_FILE:animation_channels> EXIT 0
                      EXPECT "PCHIP \\(monotone\\)</text>")
crspline_example_test(animation_channels_gltf COMMAND $<TARGET_FILE:animation_channels> --gltf
                      EXIT 0 EXPECT "^frame,time,x,y,z\n0,0.0000,0.00000,0.00000,0.00000\n1,0.0167,")
crspline_example_test(animation_channels_bad_argument COMMAND $<TARGET_FILE:animation_channels>
                      --nope EXIT 2 EXPECT "unknown argument '--nope'")

crspline_example_test(
  clip_player COMMAND $<TARGET_FILE:clip_player> EXIT 0
  EXPECT "^frame,time,n0_tx,[^\n]*,w0,w1\n0,0.0000,0.00000,0.00000,0.00000,0.00000,0.00000,0.00000,1.00000,1.00000,1.00000,1.00000,")
if(TinyGLTF_FOUND)
  crspline_example_test(
    clip_player_glb COMMAND $<TARGET_FILE:clip_player> ${data}/clip.glb EXIT 0
    EXPECT "^frame,time,n0_tx,[^\n]*,w0,w1\n0,0.0000,0.00000,0.00000,0.00000,0.00000,0.00000,0.00000,1.00000,1.00000,1.00000,1.00000,")
  crspline_example_test(clip_player_missing_file COMMAND $<TARGET_FILE:clip_player> nowhere.glb
                        EXIT 1 EXPECT "clip_player: nowhere.glb")
endif()
crspline_example_test(clip_player_bad_argument COMMAND $<TARGET_FILE:clip_player> --nope EXIT 2
                      EXPECT "unknown argument '--nope'")

crspline_example_test(camera_rail COMMAND $<TARGET_FILE:camera_rail> EXIT 0
                      EXPECT "^time,x,y,z,rail_w,rail_x,rail_y,rail_z,look_w,look_x,look_y,look_z,look_speed\n0.0000,0.00000,0.00000,1.00000,")
crspline_example_test(camera_rail_svg COMMAND $<TARGET_FILE:camera_rail> --svg EXIT 0
                      EXPECT "<path fill=\"none\" stroke=\"#888\" stroke-width=\"2\" d=\"M [^\"]+ C ")
crspline_example_test(camera_rail_bad_argument COMMAND $<TARGET_FILE:camera_rail> --nope EXIT 2
                      EXPECT "unknown argument '--nope'")

crspline_example_test(racing_line COMMAND $<TARGET_FILE:racing_line> EXIT 0
                      EXPECT "Fastest lap of a [0-9]+ m track: [0-9.]+ s; with jerk at most 12")
crspline_example_test(racing_line_csv COMMAND $<TARGET_FILE:racing_line> --csv --jerk 20 EXIT 0
                      EXPECT "^time,distance,speed,acceleration,x,y,z\n0.0000,0.000,[0-9.]+,[-0-9.]+,0.000,0.000,0.000\n0.0167,")
crspline_example_test(racing_line_bad_jerk COMMAND $<TARGET_FILE:racing_line> --jerk 0 EXIT 2
                      EXPECT "--jerk takes a positive number, got '0'")
crspline_example_test(fit_points COMMAND $<TARGET_FILE:fit_points> -o
                      ${CMAKE_CURRENT_BINARY_DIR}/fit_points.svg EXIT 0
                      EXPECT "^1500 points, [0-9]+ keys, largest distance 0\\.0[0-9]+ \\(tolerance 0\\.0[0-9]+\\)\n$")
crspline_example_test(fit_points_csv COMMAND $<TARGET_FILE:fit_points> --tolerance 0.01
                      ${data}/square.csv EXIT 0 EXPECT "<path fill=\"none\" stroke=\"#1f77b4\"")
crspline_example_test(fit_points_bad_tolerance COMMAND $<TARGET_FILE:fit_points> --tolerance -1
                      EXIT 2 EXPECT "--tolerance takes a positive number, got '-1'")
crspline_example_test(fit_points_missing_file COMMAND $<TARGET_FILE:fit_points> ${data}/nope.csv
                      EXIT 1 EXPECT "nope.csv: cannot open the file")

crspline_example_test(svg_curves COMMAND $<TARGET_FILE:svg_curves> EXIT 0
                      EXPECT "<path fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\" d=\"M [^\"]+ C ")
crspline_example_test(svg_curves_csv COMMAND $<TARGET_FILE:svg_curves> ${data}/square.csv EXIT 0
                      EXPECT "centripetal")
crspline_example_test(svg_curves_missing_file COMMAND $<TARGET_FILE:svg_curves> ${data}/nope.csv
                      EXIT 1 EXPECT "nope.csv: cannot open the file")
crspline_example_test(svg_curves_malformed COMMAND $<TARGET_FILE:svg_curves> ${data}/malformed.csv
                      EXIT 1 EXPECT "malformed.csv:4: expected 2 or 3 numbers separated by commas, got '3,x'")
crspline_example_test(svg_curves_too_few COMMAND $<TARGET_FILE:svg_curves> ${data}/one_point.csv
                      EXIT 1 EXPECT "needs at least 2 points, got 1")

crspline_example_test(resample_points COMMAND $<TARGET_FILE:resample_points> -n 5 EXIT 0
                      STDIN ${data}/square.csv EXPECT "^0,0\n[^\n]+\n[^\n]+\n[^\n]+\n4,4\n$")
crspline_example_test(resample_points_3d COMMAND $<TARGET_FILE:resample_points> -n 3 --closed
                      EXIT 0 STDIN ${data}/helix.csv EXPECT "^1,0,0\n[^\n]+\n1,0,0\n$")
crspline_example_test(resample_points_by_parameter COMMAND $<TARGET_FILE:resample_points> -n 3
                      --parameter EXIT 0 STDIN ${data}/square.csv EXPECT "^0,0\n4,0\n4,4\n$")
crspline_example_test(resample_points_coincident COMMAND $<TARGET_FILE:resample_points> EXIT 1
                      STDIN ${data}/coincident.csv EXPECT "<stdin>:3: crspline::CatmullRomCurve: points 1 and 2 are 0 apart.*\\(points 1 and 2 are lines 2 and 3\\)")
crspline_example_test(resample_points_file COMMAND $<TARGET_FILE:resample_points> -n 3
                      --parameter ${data}/square.csv EXIT 0 EXPECT "^0,0\n4,0\n4,4\n$")
crspline_example_test(resample_points_missing_file COMMAND $<TARGET_FILE:resample_points>
                      ${data}/nope.csv EXIT 1 EXPECT "nope.csv: cannot open the file")
# The CSV reader: a '+', tabs and spaces are numbers' company, a header only
# comes first and has no number, nothing is dropped without a word.
crspline_example_test(resample_points_signs_and_tabs COMMAND $<TARGET_FILE:resample_points> -n 3 --alpha 0
                      --parameter ${data}/signs.csv EXIT 0 EXPECT "^1,0\n2,1\n3,4\n$")
crspline_example_test(resample_points_out_of_range COMMAND $<TARGET_FILE:resample_points>
                      ${data}/out_of_range.csv EXIT 1 EXPECT "out_of_range.csv:1: '1e400' is out of the range of a double")
crspline_example_test(resample_points_late_header COMMAND $<TARGET_FILE:resample_points>
                      ${data}/late_header.csv EXIT 1 EXPECT "late_header.csv:2: expected 2 or 3 numbers separated by commas, got 'x,y'")
crspline_example_test(resample_points_not_finite COMMAND $<TARGET_FILE:resample_points>
                      ${data}/not_finite.csv EXIT 1 EXPECT "not_finite.csv:4: crspline::CatmullRomCurve: point 1 has a non-finite coordinate \\(y = nan\\) \\(point 1 is line 4\\)")
crspline_example_test(svg_curves_3d COMMAND $<TARGET_FILE:svg_curves> ${data}/helix.csv EXIT 0
                      EXPECT "3D points drawn in x-y")
foreach(example IN LISTS CRSPLINE_EXAMPLES)
  crspline_example_test(${example}_help COMMAND $<TARGET_FILE:${example}> --help EXIT 0
                        EXPECT "^usage: ${example}")
endforeach()
# Arguments that are missing or wrong say what is wrong.
crspline_example_test(animation_channels_o_without_file COMMAND $<TARGET_FILE:animation_channels> -o
                      EXIT 2 EXPECT "-o needs a file name")
crspline_example_test(animation_channels_gltf_to_file COMMAND $<TARGET_FILE:animation_channels>
                      --gltf -o ${CMAKE_CURRENT_BINARY_DIR}/animation_channels.csv EXIT 0 EXPECT "^$")
crspline_example_test(svg_curves_o_without_file COMMAND $<TARGET_FILE:svg_curves> -o EXIT 2
                      EXPECT "-o needs a file name")
crspline_example_test(resample_points_n_without_value COMMAND $<TARGET_FILE:resample_points> -n
                      EXIT 2 EXPECT "-n needs a value")
crspline_example_test(resample_points_directory COMMAND $<TARGET_FILE:resample_points> ${data}
                      EXIT 1 EXPECT "testdata: is a directory, not a file of points")
crspline_example_test(resample_points_spaces COMMAND $<TARGET_FILE:resample_points>
                      ${data}/spaces.csv EXIT 1 EXPECT "spaces.csv:1: numbers separated by spaces, not commas: '0 0'")
crspline_example_test(resample_points_bad_count COMMAND $<TARGET_FILE:resample_points> -n many
                      EXIT 2 STDIN ${data}/square.csv EXPECT "-n wants a whole number")
