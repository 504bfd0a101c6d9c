// fuzz_entries.h: the libFuzzer entry functions of tests/fuzz, callable from ordinary tests.
//
// Each tests/fuzz/fuzz_<name>.cpp is compiled into reliability_tests with its
// LLVMFuzzerTestOneInput renamed to duet_fuzz_<name> (see CMakeLists.txt); the generated
// fuzz_entries.cpp lists every known target, with a null entry for one not built here (its
// source has not landed, or its plug-in is left out of DUET_PLUGINS).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

using FuzzEntryFunction = int (*)(const uint8_t* data, size_t size);

struct FuzzEntry {
    std::string target;          // "fuzz_midi": the fuzz target and its crash folder's name
    FuzzEntryFunction function;  // nullptr when not built in this tree
};

const std::vector<FuzzEntry>& fuzz_entries();
