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

add_library(tessera_lab_common OBJECT common/grader.cpp)
target_link_libraries(tessera_lab_common PUBLIC tessera_engine_objects PRIVATE tessera_warnings)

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
    # The object of the replaced file, as CMake names it (e.g. .../ssao.cpp.o).
    string(REGEX REPLACE "^(shaders_cpp|engine)/" "" relative ${real_file})
    string(REPLACE "." "\\." pattern "/${relative}.o$")
    # A shader with lane entry points is compiled for every instruction set, the student's
    # file too; base objects first (shaders_cpp/CMakeLists.txt says why).
    set(isa_objects)
    foreach(isa IN LISTS tessera_shader_isas)
      list(APPEND isa_objects $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects_${isa}>,EXCLUDE,${pattern}>)
    endforeach()
    if(${PROJECT_SOURCE_DIR}/${real_file} IN_LIST tessera_lane_shader_sources)
      tessera_shader_isa_objects(${lab}_student ${CMAKE_CURRENT_SOURCE_DIR}/${lab}/${base})
      foreach(isa IN LISTS tessera_shader_isas)
        list(APPEND isa_objects $<TARGET_OBJECTS:${lab}_student_${isa}>)
      endforeach()
    endif()
    add_executable(${lab}_grader ${grade} ${CMAKE_CURRENT_SOURCE_DIR}/${lab}/${base}
      $<TARGET_OBJECTS:tessera_lab_common>
      $<FILTER:$<TARGET_OBJECTS:tessera_engine_objects>,EXCLUDE,${pattern}>
      $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects>,EXCLUDE,${pattern}>
      $<TARGET_OBJECTS:tessera_core_objects>
      ${isa_objects})
    target_include_directories(${lab}_grader PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR})
    target_link_libraries(${lab}_grader PRIVATE ${tessera_engine_deps} tessera_warnings)
    # A starter's TODOs leave parameters unused on purpose.
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${lab}/${base} PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")

    add_executable(${lab}_grader_solution ${grade} $<TARGET_OBJECTS:tessera_lab_common>)
    target_link_libraries(${lab}_grader_solution PRIVATE tessera_engine tessera_warnings)
  endif()
  list(APPEND tessera_labs ${lab})
endforeach()
set(tessera_labs ${tessera_labs} PARENT_SCOPE)
