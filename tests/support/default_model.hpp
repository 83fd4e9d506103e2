// The default model for the tests that link the model layer (scenario, controller).
#pragma once

#include "model_files.hpp"
#include "scenario_files.hpp"

namespace vibwalk::test {

/// models/deleva_male.xml, loaded once.
inline const Model& default_model() {
  return deleva();
}

}  // namespace vibwalk::test
