#pragma once
// Private to dlm/model: the checks the model file and the constructor share.

#include <string>

#include "dlm/model/network.h"

namespace s2t::dlm::model {

/// Throws ModelError(where, ...) unless every size of the shape is one a
/// network can be built with (and a file may honestly promise).
void validateShape(const NetworkShape& shape, const std::string& where);

}  // namespace s2t::dlm::model
