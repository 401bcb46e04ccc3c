// The C++ API of cobra in one include.
#pragma once
#include "cobra/animation.hpp"
#include "cobra/decoder.hpp"
#include "cobra/encoder.hpp"
#include "cobra/error.hpp"
#include "cobra/gltf.hpp"
#include "cobra/io.hpp"
#include "cobra/join.hpp"
#include "cobra/metrics.hpp"
#include "cobra/streaming_decoder.hpp"
#include "cobra/version.hpp"
