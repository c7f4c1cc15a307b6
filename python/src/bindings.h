#pragma once
// What the files of the Python module share: the handles Python holds and the
// functions that add each concept's classes to the module.
//
// Ownership: a handle holds the C++ object by shared_ptr to const, as the
// planner does, so a World or Model stays alive while any Planner or result
// that came from it does; none is ever changed after construction, which is
// what lets Python threads use one handle at once with the GIL released.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "dlm/model/directive_model.h"
#include "planning/planner.h"
#include "planning/world.h"

namespace s2t::python {

/// A loaded model and the file it came from (for repr and errors).
struct ModelHandle {
  std::shared_ptr<const dlm::model::DirectiveModel> model;
  std::string path;
};

/// A world and the name a picture's title gives it (the scenario's name, or the map file).
struct WorldHandle {
  std::shared_ptr<const planning::World> world;
  std::string name;
};

void bindErrors(pybind11::module_& m);
void bindModel(pybind11::module_& m);
void bindWorld(pybind11::module_& m);
void bindResult(pybind11::module_& m);
void bindPlanner(pybind11::module_& m);
void bindRender(pybind11::module_& m);

}  // namespace s2t::python
