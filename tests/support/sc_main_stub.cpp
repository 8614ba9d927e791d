// libsystemc references sc_main; Catch2 provides main. Tests that run a simulation do it in
// their own TEST_CASE, and ctest gives each TEST_CASE its own process.
extern "C" int sc_main(int, char**) { return 0; }
