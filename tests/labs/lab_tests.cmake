# Every lab's grader fails the untouched starter and passes the reference solution, and the
# instructor's kit command produces a kit without solutions (labs/README.md).
foreach(lab IN LISTS tessera_labs)
  add_test(NAME lab.${lab}.starter_fails
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/expect_grade.sh 1 $<TARGET_FILE:${lab}_grader> ${PROJECT_SOURCE_DIR}/labs/${lab}/expected
            ${CMAKE_CURRENT_BINARY_DIR}/lab_out/${lab}_starter)
  add_test(NAME lab.${lab}.solution_passes
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/expect_grade.sh 0 $<TARGET_FILE:${lab}_grader_solution> ${PROJECT_SOURCE_DIR}/labs/${lab}/expected
            ${CMAKE_CURRENT_BINARY_DIR}/lab_out/${lab}_solution)
  set_tests_properties(lab.${lab}.starter_fails lab.${lab}.solution_passes PROPERTIES LABELS lab)
endforeach()
add_test(NAME lab.kit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_kit.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/lab_kit
                              $<TARGET_FILE:tessera_solution_check>)
set_tests_properties(lab.kit PROPERTIES LABELS lab TIMEOUT 300)
# The starters' TODOs state contracts (what to compute, which rule), never the solution's code.
add_test(NAME lab.starters_state_contracts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_starters.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:tessera_solution_check>)
set_tests_properties(lab.starters_state_contracts PROPERTIES LABELS lab)

# The graders' results for Gradescope, GitHub Classroom, PrairieLearn and Tessera's JSON,
# validated against each platform's documented fields (lab 2: its checks are quick).
add_executable(check_autograder_json labs/check_autograder_json.cpp)
target_link_libraries(check_autograder_json PRIVATE nlohmann_json::nlohmann_json tessera_warnings)
add_test(NAME lab.autograding_formats
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_autograding.sh $<TARGET_FILE:lab02_ssao_kernel_grader_solution>
          $<TARGET_FILE:lab02_ssao_kernel_grader> ${PROJECT_SOURCE_DIR}/labs/lab02_ssao_kernel/expected
          $<TARGET_FILE:check_autograder_json> ${CMAKE_CURRENT_BINARY_DIR}/lab_autograding)
set_tests_properties(lab.autograding_formats PROPERTIES LABELS lab)

# The Gradescope bundle, tried in a local /autograder layout: builds a kit from scratch
# (minutes), so only on request (labs/README.md has the figures of a run).
option(TESSERA_BUNDLE_TEST "Test the Gradescope autograder bundle (builds a student kit)" OFF)
if(TESSERA_BUNDLE_TEST)
  add_test(NAME lab.gradescope_bundle COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_gradescope_bundle.sh ${PROJECT_SOURCE_DIR}
                                              $<TARGET_FILE:check_autograder_json> ${CMAKE_CURRENT_BINARY_DIR}/lab_bundle)
  set_tests_properties(lab.gradescope_bundle PROPERTIES LABELS lab RUN_SERIAL ON TIMEOUT 3000)
endif()

# Batch grading of a generated class (scripts/lab.sh grade-all). It configures and builds the
# release tree it runs from, so it runs alone, and only in the release build (the one with
# the mutants: the sanitizer builds have their own trees).
if(TESSERA_LAB_MUTANTS)
  add_test(NAME lab.grade_all COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_grade_all.sh ${PROJECT_SOURCE_DIR}
                                      ${CMAKE_CURRENT_BINARY_DIR}/lab_grade_all)
  set_tests_properties(lab.grade_all PROPERTIES LABELS lab RUN_SERIAL ON TIMEOUT 900)
  add_test(NAME lab.classroom COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_classroom.sh ${PROJECT_SOURCE_DIR}
                                      $<TARGET_FILE:lab02_ssao_kernel_grader_solution> ${CMAKE_CURRENT_BINARY_DIR}/lab_classroom)
  set_tests_properties(lab.classroom PROPERTIES LABELS lab RUN_SERIAL ON TIMEOUT 600)
endif()

# Mutation tests of the graders (labs/<lab>/mistakes.md). Each mistake a lab lists is applied
# to the lab's solution as tests/labs/mutants/<lab>/<id>.txt says (the solution's text, a line
# "====", the text the student wrote instead; it must occur exactly once; several such edits
# separated by a line "----"), compiled into a
# grader of its own, and graded: the grade must fail, name the mistake ("[mistake: <id>]"),
# and score above the starter and below full marks. A mistake listed without a mutant, or a
# mutant that no longer applies to the solution, stops the configure step.
foreach(lab IN LISTS tessera_labs)
  if(NOT TESSERA_LAB_MUTANTS)
    break()
  endif()
  set(mistakes_md ${PROJECT_SOURCE_DIR}/labs/${lab}/mistakes.md)
  set(mutant_dir ${CMAKE_CURRENT_SOURCE_DIR}/labs/mutants/${lab})
  if(NOT EXISTS ${mistakes_md})
    continue()
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${mistakes_md})
  file(STRINGS ${mistakes_md} headings REGEX "^### `[a-z0-9-]+`")
  set(listed)
  foreach(h IN LISTS headings)
    string(REGEX REPLACE "^### `([a-z0-9-]+)`.*" "\\1" id "${h}")
    list(APPEND listed ${id})
  endforeach()
  file(GLOB mutant_files ${mutant_dir}/*.txt)
  set(mutants)
  foreach(f IN LISTS mutant_files)
    get_filename_component(id ${f} NAME_WE)
    list(APPEND mutants ${id})
  endforeach()
  foreach(id IN LISTS listed)
    if(NOT id IN_LIST mutants)
      message(FATAL_ERROR "labs/${lab}/mistakes.md lists `${id}`, but tests/labs/mutants/${lab}/${id}.txt does not exist")
    endif()
  endforeach()
  set(real_file ${tessera_lab_${lab}_file})
  get_filename_component(base ${real_file} NAME)
  file(READ ${PROJECT_SOURCE_DIR}/${real_file} solution)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${real_file})
  foreach(id IN LISTS mutants)
    if(NOT id IN_LIST listed)
      message(FATAL_ERROR "tests/labs/mutants/${lab}/${id}.txt: `${id}` is not a mistake labs/${lab}/mistakes.md lists")
    endif()
    set(f ${mutant_dir}/${id}.txt)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
    file(READ ${f} spec)
    # One or more edits, separated by a line "----"; each the solution's text, "====", the mutant's.
    set(mutated "${solution}")
    while(NOT spec STREQUAL "")
      string(FIND "${spec}" "\n----\n" next)
      if(next LESS 0)
        set(edit "${spec}")
        set(spec "")
      else()
        string(SUBSTRING "${spec}" 0 ${next} edit)
        math(EXPR rest "${next} + 6")
        string(SUBSTRING "${spec}" ${rest} -1 spec)
      endif()
      string(FIND "${edit}" "\n====\n" split)
      if(split LESS 0)
        message(FATAL_ERROR "${f}: no line '====' between the solution's text and the mutant's")
      endif()
      string(SUBSTRING "${edit}" 0 ${split} find)
      math(EXPR rest "${split} + 6")
      string(SUBSTRING "${edit}" ${rest} -1 replace)
      string(REGEX REPLACE "\n$" "" replace "${replace}")
      string(FIND "${mutated}" "${find}" first)
      string(FIND "${mutated}" "${find}" last REVERSE)
      if(first LESS 0 OR NOT first EQUAL last)
        message(FATAL_ERROR "${f}: its text occurs ${first}..${last} in ${real_file}, not exactly once: update the mutant to the solution")
      endif()
      string(REPLACE "${find}" "${replace}" mutated "${mutated}")
    endwhile()
    set(mutant_file ${CMAKE_CURRENT_BINARY_DIR}/lab_mutants/${lab}/${id}/${base})
    file(CONFIGURE OUTPUT ${mutant_file} CONTENT "${mutated}" @ONLY)
    string(REPLACE "-" "_" target_id ${id})
    # A student's mistake may leave a variable unused: the mutant is compiled without warnings.
    set_source_files_properties(${mutant_file} PROPERTIES COMPILE_OPTIONS "-w")
    tessera_lab_grader(${lab}_mutant_${target_id} ${lab} ${real_file} ${mutant_file})
    add_test(NAME lab.${lab}.mutant.${id}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labs/expect_mutant.sh ${id} $<TARGET_FILE:${lab}_mutant_${target_id}>
              $<TARGET_FILE:${lab}_grader> ${PROJECT_SOURCE_DIR}/labs/${lab}/expected ${CMAKE_CURRENT_BINARY_DIR}/lab_out/${lab}_mutant_${id})
    set_tests_properties(lab.${lab}.mutant.${id} PROPERTIES LABELS "lab;mutant")
  endforeach()
endforeach()
