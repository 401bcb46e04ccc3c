// Marks the public C++ API for export from the shared library; everything else is built hidden.
#pragma once
#define COBRA_EXPORT __attribute__((visibility("default")))
