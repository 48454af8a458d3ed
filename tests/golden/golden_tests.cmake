# Golden-image tests: render each scene of scenes.txt, then compare every stage's output with
# the committed image in tests/golden/<name>/ through `tessera compare`. The images were made
# by scripts/update-golden.sh (see README.md here); CI never updates them.
set(TESSERA_GOLDEN_STAGES albedo.png normal.exr position.exr depth.exr ssao.exr ssao_blur.exr lighting.exr final.png)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/golden/scenes.txt golden_lines REGEX "^[a-z]")
foreach(line IN LISTS golden_lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(GET fields 0 name)
  list(GET fields 1 scene)
  list(GET fields 2 width)
  list(GET fields 3 height)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/golden_out/${name})
  add_test(NAME golden.${name}.render
    COMMAND tessera render ${scene} --width ${width} --height ${height} --threads 2 --out ${out} --quiet
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden.${name}.render PROPERTIES FIXTURES_SETUP golden_${name} LABELS golden)
  foreach(stage IN LISTS TESSERA_GOLDEN_STAGES)
    if(stage MATCHES "png$")
      set(tolerance --fail 0.006 --failpercent 0.1)   # 1.5 / 255: one 8-bit step of rounding
    else()
      set(tolerance --fail 0.001 --failpercent 0.1)   # edge pixels may flip between platforms
    endif()
    add_test(NAME golden.${name}.${stage}
      COMMAND tessera compare ${CMAKE_CURRENT_SOURCE_DIR}/golden/${name}/${stage} ${out}/${stage} ${tolerance}
              --diff ${out}/diff_${stage}.png)
    set_tests_properties(golden.${name}.${stage} PROPERTIES FIXTURES_REQUIRED golden_${name} LABELS golden)
  endforeach()
endforeach()
