#pragma once
// Writing result files: the site library's atomic write, under the apps' name.

#include "site/site_loader.hpp"

namespace tandem::apps {

using site::write_file_atomically;

}  // namespace tandem::apps
