// Carries the precompiled header of the tests (tests/CMakeLists.txt, dynobs_test_pch).
