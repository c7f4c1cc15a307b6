// The project's error types as Python exceptions: s2t.Error for core::Error
// (every file or input the project cannot use), a subclass per module's error,
// each raised with the C++ what() as its message and the error's source, field
// and problem as attributes. Arguments Python itself gets wrong stay TypeError
// and ValueError (arrays.h); plan outcomes stay statuses (PlanResult.status).
#include <pybind11/pybind11.h>

#include "core/error.h"
#include "dlm/model/directive_model.h"
#include "dlm/text/tokenizer.h"
#include "maps/map_error.h"
#include "python/src/bindings.h"
#include "speech/audio.h"
#include "speech/recognizer.h"

namespace py = pybind11;

namespace s2t::python {
namespace {

// Exception classes live as long as the interpreter: each is created with one
// reference, which this file keeps (the module takes another), so the pointers
// below stay valid whatever a script does to the module's attributes.
struct ErrorClasses {
  PyObject* error = nullptr;
  PyObject* map = nullptr;
  PyObject* model = nullptr;
  PyObject* tokenizer = nullptr;
  PyObject* audio = nullptr;
  PyObject* recognizer = nullptr;
} classes;

PyObject* newClass(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("s2t.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!cls) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

void raise(PyObject* cls, const core::Error& e) {
  py::object instance = py::reinterpret_steal<py::object>(PyObject_CallFunction(cls, "s", e.what()));
  if (!instance) return;  // the call set its own Python error
  instance.attr("source") = e.source();
  instance.attr("field") = e.field();
  instance.attr("problem") = e.problem();
  PyErr_SetObject(cls, instance.ptr());
}

}  // namespace

void bindErrors(py::module_& m) {
  classes.error = newClass(m, "Error", PyExc_Exception,
                           "A file, stream or input the project cannot use (C++ s2t::core::Error). str() is "
                           "'<source>: <problem>'; .source, .field and .problem hold the parts.");
  classes.map = newClass(m, "MapError", classes.error, "A map or scenario file that cannot be used (maps::MapError).");
  classes.model =
      newClass(m, "ModelError", classes.error, "A model file that cannot be used (dlm::model::ModelError).");
  classes.tokenizer =
      newClass(m, "TokenizerError", classes.error, "A tokenizer that cannot be used (dlm::text::TokenizerError).");
  classes.audio = newClass(m, "AudioError", classes.error, "A recording that cannot be used (speech::AudioError).");
  classes.recognizer =
      newClass(m, "RecognizerError", classes.error, "Speech models that cannot be used (speech::RecognizerError).");
  // Most derived first: a MapError is also a core::Error.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const maps::MapError& e) {
      raise(classes.map, e);
    } catch (const dlm::model::ModelError& e) {
      raise(classes.model, e);
    } catch (const dlm::text::TokenizerError& e) {
      raise(classes.tokenizer, e);
    } catch (const speech::AudioError& e) {
      raise(classes.audio, e);
    } catch (const speech::RecognizerError& e) {
      raise(classes.recognizer, e);
    } catch (const core::Error& e) {
      raise(classes.error, e);
    }
  });
}

}  // namespace s2t::python
