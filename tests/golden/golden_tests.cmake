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
  # Each scene twice: one pixel at a time (--threads 0, every shader's scalar instantiation)
  # and on the widest lanes (--threads 2), against the same images.
  foreach(path scalar lanes)
    set(threads 2)
    if(path STREQUAL "scalar")
      set(threads 0)
    endif()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/golden_out/${name}_${path})
    add_test(NAME golden.${name}.${path}.render
      COMMAND tessera render ${scene} --width ${width} --height ${height} --threads ${threads} --out ${out} --quiet
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(golden.${name}.${path}.render PROPERTIES FIXTURES_SETUP golden_${name}_${path} LABELS golden)
    foreach(stage IN LISTS TESSERA_GOLDEN_STAGES)
      # A pixel fails past one rounding step; a stage fails past 0.1 % failed pixels (an edge
      # pixel may flip between platforms), or at once if any pixel is off by more than the hard
      # cap: garbage in a few pixels (a broken load or store) never hides in the 0.1 %.
      if(stage MATCHES "png$")
        set(tolerance --fail 0.006 --failpercent 0.1 --hardfail 0.1)   # 1.5 / 255; cap 25 / 255
      elseif(stage MATCHES "^ssao")
        set(tolerance --fail 0.001 --failpercent 0.1 --hardfail 0.07)  # cap: one of 16 samples flipped
      elseif(stage STREQUAL "normal.exr")
        set(tolerance --fail 0.001 --failpercent 0.1 --hardfail 2.0)   # unit vectors differ by at most 2
      else()
        set(tolerance --fail 0.001 --failpercent 0.1 --hardfail 1.0)
      endif()
      add_test(NAME golden.${name}.${path}.${stage}
        COMMAND tessera compare ${CMAKE_CURRENT_SOURCE_DIR}/golden/${name}/${stage} ${out}/${stage} ${tolerance}
                --diff ${out}/diff_${stage}.png)
      set_tests_properties(golden.${name}.${path}.${stage} PROPERTIES FIXTURES_REQUIRED golden_${name}_${path} LABELS golden)
    endforeach()
  endforeach()
endforeach()
