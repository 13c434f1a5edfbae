#pragma once
// Writing result files: common's atomic write, under the apps' name.

#include "common/file_io.hpp"

namespace tandem::apps {

using common::write_file_atomically;

}  // namespace tandem::apps
