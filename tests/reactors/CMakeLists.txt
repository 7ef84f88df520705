# reactors/rotary_drum in process (sources handed to it, balances and the analytic plug flow)
# and end to end through the xdem program with a bed of wet particles (balances, restart, bad input).
xdem_add_test(test_rotary_drum_gas SOURCES test_rotary_drum_gas.cpp LIBS xdem_reactors_rotary_drum xdem_flowsheet xdem_io)
xdem_add_test(test_rotary_drum_gas_cli SOURCES test_rotary_drum_gas_cli.cpp LIBS xdem_io LABEL cli)
add_dependencies(test_rotary_drum_gas_cli xdem)
target_compile_definitions(test_rotary_drum_gas_cli PRIVATE XDEM_BINARY="$<TARGET_FILE:xdem>")
