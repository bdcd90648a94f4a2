# The bad-input catalogue (docs/bad-inputs.md): every case run against the CLI and checked, and the
# document's table checked against the cases (bad_inputs.py --markdown regenerates it).
add_test(NAME robustness_bad_inputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py --cli $<TARGET_FILE:jetridge_cli>
                 --doc ${CMAKE_SOURCE_DIR}/docs/bad-inputs.md)
set_tests_properties(robustness_bad_inputs PROPERTIES TIMEOUT 2400)
