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
