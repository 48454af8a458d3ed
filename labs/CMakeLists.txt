# The labs' graders (labs/README.md). For each lab in labs.txt:
#   <lab>_grader           grades the student's file: in this repository the starter,
#                          labs/<lab>/<file>, linked in place of the engine's own file; in a
#                          student kit (labs/KIT) the file at its real path, which is the
#                          student's work.
#   <lab>_grader_solution  grades the reference solution (the engine's own file); not in a kit.
# Only the replaced file is compiled again: everything else links the engine's objects.
set(tessera_lab_kit OFF)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/KIT)
  set(tessera_lab_kit ON)
endif()

# The instructor's check that a kit holds no solution in any form (scripts/lab.sh kit).
add_executable(tessera_solution_check tools/solution_check.cpp)
target_link_libraries(tessera_solution_check PRIVATE tessera_warnings)
# The instructor's gradebook for a batch of submissions (scripts/lab.sh grade-all).
add_executable(tessera_gradebook tools/gradebook.cpp)
target_link_libraries(tessera_gradebook PRIVATE nlohmann_json::nlohmann_json tessera_warnings)

add_library(tessera_lab_common OBJECT common/grader.cpp common/grade_report.cpp)
target_link_libraries(tessera_lab_common PUBLIC tessera_engine_objects PRIVATE tessera_warnings)

# A grader for `lab` that links `student_file` in place of the engine's file `real_file`
# (the starter, or a mutant of the solution: tests/labs/lab_tests.cmake). Only that file is
# compiled again, for every instruction set when it is a lane shader; the grader's own
# objects (${lab}_grade) and everything else are the engine's.
function(tessera_lab_grader target lab real_file student_file)
  string(REGEX REPLACE "^(shaders_cpp|engine)/" "" relative ${real_file})
  string(REPLACE "." "\\." pattern "/${relative}.o$")
  # A shader with lane entry points is compiled for every instruction set, the student's
  # file too; base objects first (shaders_cpp/CMakeLists.txt says why).
  set(isa_objects)
  foreach(isa IN LISTS tessera_shader_isas)
    list(APPEND isa_objects $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects_${isa}>,EXCLUDE,${pattern}>)
  endforeach()
  if(${PROJECT_SOURCE_DIR}/${real_file} IN_LIST tessera_lane_shader_sources)
    tessera_shader_isa_objects(${target}_file ${student_file})
    foreach(isa IN LISTS tessera_shader_isas)
      list(APPEND isa_objects $<TARGET_OBJECTS:${target}_file_${isa}>)
    endforeach()
  endif()
  add_executable(${target} ${student_file}
    $<TARGET_OBJECTS:${lab}_grade>
    $<TARGET_OBJECTS:tessera_lab_common>
    $<FILTER:$<TARGET_OBJECTS:tessera_engine_objects>,EXCLUDE,${pattern}>
    $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects>,EXCLUDE,${pattern}>
    $<TARGET_OBJECTS:tessera_core_objects>
    ${isa_objects})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${tessera_engine_deps} tessera_warnings)
endfunction()

file(STRINGS labs.txt lab_lines REGEX "^lab")
foreach(line IN LISTS lab_lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(GET fields 0 lab)
  list(GET fields 1 real_file)
  get_filename_component(base ${real_file} NAME)
  set(grade ${CMAKE_CURRENT_SOURCE_DIR}/${lab}/grade.cpp)

  if(tessera_lab_kit)
    add_executable(${lab}_grader ${grade} $<TARGET_OBJECTS:tessera_lab_common>)
    target_link_libraries(${lab}_grader PRIVATE tessera_engine tessera_warnings)
  else()
    add_library(${lab}_grade OBJECT ${grade})
    target_link_libraries(${lab}_grade PRIVATE tessera_engine_objects tessera_warnings)
    tessera_lab_grader(${lab}_grader ${lab} ${real_file} ${CMAKE_CURRENT_SOURCE_DIR}/${lab}/${base})
    # A starter's TODOs leave parameters unused on purpose.
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${lab}/${base} PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")

    add_executable(${lab}_grader_solution $<TARGET_OBJECTS:${lab}_grade> $<TARGET_OBJECTS:tessera_lab_common>)
    target_link_libraries(${lab}_grader_solution PRIVATE tessera_engine tessera_warnings)
  endif()
  list(APPEND tessera_labs ${lab})
  set(tessera_lab_${lab}_file ${real_file})
  set(tessera_lab_${lab}_file ${real_file} PARENT_SCOPE)
endforeach()

# Batch grading (scripts/lab.sh grade-all): one grader per submission, built like a mutant's:
# only the student's file is compiled, warnings not as errors. TESSERA_LAB_SUBMISSIONS names
# a file of "target<TAB>lab<TAB>path" lines written by lab.sh.
set(TESSERA_LAB_SUBMISSIONS "" CACHE FILEPATH "scripts/lab.sh grade-all: the submissions to build graders for")
if(TESSERA_LAB_SUBMISSIONS AND EXISTS "${TESSERA_LAB_SUBMISSIONS}" AND NOT tessera_lab_kit)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TESSERA_LAB_SUBMISSIONS})
  file(STRINGS ${TESSERA_LAB_SUBMISSIONS} submissions)
  foreach(line IN LISTS submissions)
    string(REPLACE "\t" ";" fields "${line}")
    list(GET fields 0 target)
    list(GET fields 1 lab)
    list(GET fields 2 file)
    tessera_lab_grader(${target} ${lab} ${tessera_lab_${lab}_file} ${file})
    set_source_files_properties(${file} PROPERTIES COMPILE_OPTIONS "-Wno-error;-Wno-unused-parameter")
    # Built only when asked for by name: one submission that does not compile must not break
    # the build of everything else.
    set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
    foreach(isa IN LISTS tessera_shader_isas)
      if(TARGET ${target}_file_${isa})
        set_target_properties(${target}_file_${isa} PROPERTIES EXCLUDE_FROM_ALL ON)
      endif()
    endforeach()
  endforeach()
endif()
set(tessera_labs ${tessera_labs} PARENT_SCOPE)
