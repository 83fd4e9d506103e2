// Reading and writing subject model files (tinyxml2). See docs/model-format.md.
#pragma once

#include <optional>
#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/model.hpp"

namespace vibwalk {

/// Loads, checks and resolves (scales) a model file. Every problem of the file is added
/// to `diag`; returns nothing if any of them is an error.
std::optional<Model> load_model(const std::string& path, Diagnostics& diag);
/// The same from XML text; `path` only names it in messages.
std::optional<Model> load_model_from_string(const std::string& xml, const std::string& path,
                                            Diagnostics& diag);
/// Writes the model's file values (not the scaled ones), so load, save, load keeps every value.
std::string model_to_xml(const Model& model);
bool save_model(const Model& model, const std::string& path, std::string* error = nullptr);

/// Recomputes every resolved value from the file values (after editing subject height or
/// mass, say). Checks nothing.
void resolve_model(Model& model);

/// Links names to indices (segments, joints, path points), puts the tree's root segment
/// first, and checks the whole model (tree, references, ranges). Used by the loader;
/// public so that code-built models are checked the same way. Call resolve_model after.
void check_model(Model& model, const std::string& path, Diagnostics& diag);

/// After resolve_model: every resolved value (lengths, masses, inertias, pivots, muscle
/// constants and paths) is finite, else an error for the first that is not ("segment
/// 'head': the inertia is 'inf inf inf' after scaling ..."). False on an error.
bool check_resolved_model(const Model& model, const std::string& path, Diagnostics& diag);

}  // namespace vibwalk
