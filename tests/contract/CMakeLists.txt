# The contract battery: every registered component and process type through the xdem
# program (example, check, run, conservation, restart, bad parameters). It links the
# program's registrations (xdem_app) to iterate the registries and read their schemas.
xdem_add_test(test_battery SOURCES test_battery.cpp LIBS xdem_app xdem_io LABEL cli)
add_dependencies(test_battery xdem)
target_compile_definitions(test_battery PRIVATE XDEM_BINARY="$<TARGET_FILE:xdem>")
