// import sphlua: decks run from Python over the host API (sphlua/deck.hpp),
// results as dicts of numbers and numpy arrays (docs/embedding.md). The GIL
// is released while a deck runs, so Python threads run decks side by side;
// Python callbacks take it back for their call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sphlua/api/run_stats_fields.hpp>
#include <sphlua/deck.hpp>

#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> to_vector(const py::handle& h) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1) throw py::type_error("expected a 1-D sequence of numbers");
  return std::vector<double>(a.data(), a.data() + a.size());
}

// A Python value as a deck parameter's name=value text; bool first (a Python bool is an int).
void set_param(sphlua::Deck& deck, const std::string& name, const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) deck.set(name, v.cast<bool>());
  else if (py::isinstance<py::int_>(v)) deck.set(name, v.cast<long long>());
  else if (py::isinstance<py::float_>(v)) deck.set(name, v.cast<double>());
  else if (py::isinstance<py::str>(v)) deck.set(name, v.cast<std::string>());
  else throw py::type_error("parameter '" + name + "' must be a bool, an int, a float or a str");
}

py::object from_host(const sphlua::HostValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return py::none();
        else if constexpr (std::is_same_v<T, std::vector<double>>) return to_array(x);
        else return py::cast(x);
      },
      v);
}

sphlua::HostValue to_host(const py::handle& h) {
  if (h.is_none()) return std::monostate{};
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) return h.cast<long long>();
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  return to_vector(h);
}

// A Python function as sph.host.<name>: its exception becomes the deck's Lua
// error, with the Python message (formatted while the GIL is held).
sphlua::HostFunction host_function(py::function f) {
  auto fn = std::make_shared<py::function>(std::move(f));
  return [fn](const std::vector<sphlua::HostValue>& args) {
    py::gil_scoped_acquire gil;
    try {
      py::tuple py_args(args.size());
      for (std::size_t k = 0; k < args.size(); ++k) py_args[k] = from_host(args[k]);
      const py::object r = (*fn)(*py_args);
      std::vector<sphlua::HostValue> out;
      if (py::isinstance<py::tuple>(r))
        for (const py::handle item : r) out.push_back(to_host(item));
      else if (!r.is_none())
        out.push_back(to_host(r));
      return out;
    } catch (py::error_already_set& e) {
      throw std::runtime_error(e.what());
    }
  };
}

// The step view handed to an on_step callback, valid during the call only.
struct View {
  sphlua::StepView* view = nullptr;
  sphlua::StepView& get() const {
    if (!view) throw std::runtime_error("this step view belongs to a callback that has returned");
    return *view;
  }
};

py::dict series_dict(const std::map<std::string, sphlua::Series>& all) {
  py::dict d;
  for (const auto& [name, s] : all) {
    py::dict one;
    one["t"] = to_array(s.t);
    one["v"] = to_array(s.value);
    d[py::str(name)] = one;
  }
  return d;
}

py::dict stats_dict(const sphlua::RunStats& s) {
  py::dict d;
  sphlua::visit_run_stats(s, [&](const char* name, const auto& value) { d[name] = value; });
  return d;
}

// fields: True (all), False/None (none) or a list of names.
py::dict result_dict(const sphlua::DeckResult& r, const py::object& fields) {
  py::dict d;
  d["deck"] = r.deck;
  d["parameters"] = r.parameters;
  d["metrics"] = r.metrics;
  d["summary"] = py::module_::import("json").attr("loads")(r.summary_json());
  d["printed"] = r.printed;
  py::list sims;
  for (const sphlua::SimulationResult& s : r.simulations) {
    py::dict one;
    one["name"] = s.name();
    if (s.stats()) one["stats"] = stats_dict(*s.stats());
    one["series"] = series_dict(s.series());
    py::dict f;
    std::vector<std::string> names;
    if (py::isinstance<py::bool_>(fields)) {
      if (fields.cast<bool>()) names = s.fields();
    } else if (!fields.is_none()) {
      names = fields.cast<std::vector<std::string>>();
    }
    for (const std::string& name : names) f[py::str(name)] = to_array(s.field(name));
    one["fields"] = f;
    sims.append(one);
  }
  d["simulations"] = sims;
  if (!r.simulations.empty()) {  // the last simulation's, the common case of one
    const py::dict last = sims[sims.size() - 1].cast<py::dict>();
    d["series"] = last["series"];
    d["fields"] = last["fields"];
  } else {
    d["series"] = py::dict();
    d["fields"] = py::dict();
  }
  return d;
}

py::dict run(const std::string& deck_path, const py::dict& params, const py::object& out, long steps, int threads,
             bool sandbox, bool dry_run, double max_particles, double max_memory, const py::object& fields, const py::dict& functions,
             const py::object& on_step, long every, const py::object& source) {
  sphlua::Deck deck = source.is_none() ? sphlua::Deck(deck_path)
                                       : sphlua::Deck::from_source(source.cast<std::string>(), deck_path);
  for (const auto& [name, value] : params) set_param(deck, py::str(name), value);
  if (!out.is_none()) deck.output(out.cast<std::string>());
  deck.steps(steps).threads(threads).dry_run(dry_run).max_particles(max_particles).max_memory(max_memory)
      .bound_spelling("max_particles=N", "max_memory=MB");
  if (sandbox) deck.sandbox();
  for (const auto& [name, f] : functions) deck.function(py::str(name), host_function(f.cast<py::function>()));
  if (!on_step.is_none()) {
    auto fn = std::make_shared<py::function>(on_step.cast<py::function>());
    deck.on_step(every, [fn](sphlua::StepView& view) {
      py::gil_scoped_acquire gil;
      auto handle = std::make_shared<View>(View{&view});
      struct Reset {
        std::shared_ptr<View> h;
        ~Reset() { h->view = nullptr; }
      } reset{handle};
      (*fn)(handle);  // a Python exception leaves Deck::run as it is, then Python sees it again
    });
  }
  sphlua::DeckResult result;
  {
    py::gil_scoped_release released;
    result = deck.run();
  }
  return result_dict(result, fields);
}

}  // namespace

PYBIND11_MODULE(sphlua, m) {
  m.doc() = "sphlua: SPH for impact mechanics. sphlua.run(deck, params={...}) runs a Lua input deck in process "
            "and returns its metrics, summary, series and final fields (numpy arrays).";
  m.attr("__version__") = sphlua::version();

  static py::exception<sphlua::DeckError> deck_error(m, "DeckError", PyExc_RuntimeError);
  static py::exception<sphlua::DeckUsageError> usage(m, "DeckUsageError", deck_error.ptr());
  static py::exception<sphlua::DeckSyntaxError> syntax(m, "DeckSyntaxError", deck_error.ptr());
  static py::exception<sphlua::DeckOptionError> option(m, "DeckOptionError", deck_error.ptr());
  static py::exception<sphlua::DeckScriptError> script(m, "DeckScriptError", deck_error.ptr());
  static py::exception<sphlua::DeckRunError> run_error(m, "DeckRunError", deck_error.ptr());
  static py::exception<sphlua::DeckSandboxError> sandbox(m, "DeckSandboxError", deck_error.ptr());
  static py::exception<sphlua::DeckOutputError> output(m, "DeckOutputError", deck_error.ptr());
  static py::exception<sphlua::DeckInterruptedError> interrupted(m, "DeckInterruptedError", deck_error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sphlua::DeckError& e) {
      py::object type;
      switch (e.kind()) {
        case sphlua::DeckErrorKind::Usage: type = usage; break;
        case sphlua::DeckErrorKind::Syntax: type = syntax; break;
        case sphlua::DeckErrorKind::Option: type = option; break;
        case sphlua::DeckErrorKind::Script: type = script; break;
        case sphlua::DeckErrorKind::Run: type = run_error; break;
        case sphlua::DeckErrorKind::Sandbox: type = sandbox; break;
        case sphlua::DeckErrorKind::Output: type = output; break;
        case sphlua::DeckErrorKind::Interrupted: type = interrupted; break;
      }
      py::object error = type(e.what());
      error.attr("exit_code") = e.exit_code();
      error.attr("partial") = e.partial() ? py::object(result_dict(*e.partial(), py::bool_(false))) : py::none();
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });

  py::class_<View, std::shared_ptr<View>>(m, "StepView", "The state at the end of a step, in an on_step callback.")
      .def_property_readonly("time", [](const View& v) { return v.get().time(); })
      .def_property_readonly("step", [](const View& v) { return v.get().step(); })
      .def_property_readonly("dt", [](const View& v) { return v.get().dt(); })
      .def("kinetic_energy", [](const View& v, int body) { return v.get().kinetic_energy(body); }, py::arg("body") = -1)
      .def("internal_energy", [](const View& v, int body) { return v.get().internal_energy(body); }, py::arg("body") = -1)
      .def("momentum", [](const View& v, int body) { return v.get().momentum(body); }, py::arg("body") = -1)
      .def("body_index", [](const View& v, const std::string& name) { return v.get().body_index(name); })
      .def("values",
           [](const View& v, const std::string& field, int body) {
             return to_array(v.get().values(field, sphlua::Selection{body, 0, -1}));
           },
           py::arg("field"), py::arg("body") = -1)
      .def("record", [](const View& v, const std::string& name, double value) { v.get().record(name, value); })
      .def("stop", [](const View& v, const std::string& reason) { v.get().stop(reason); });

  m.def("run", &run, py::arg("deck"), py::kw_only(), py::arg("params") = py::dict(), py::arg("out") = py::none(),
        py::arg("steps") = 0, py::arg("threads") = 0, py::arg("sandbox") = false, py::arg("dry_run") = false,
        py::arg("max_particles") = 0.0, py::arg("max_memory") = 0.0,
        py::arg("fields") = true, py::arg("functions") = py::dict(), py::arg("on_step") = py::none(),
        py::arg("every") = 1, py::arg("source") = py::none(),
        R"(Runs a deck in process and returns a dict: deck, parameters, metrics, summary (summary.json as a dict),
printed (the dry-run description), series {name: {"t": array, "v": array}} and fields {name: array} of the
last simulation, and simulations (each with name, stats, series, fields).

params: {name: value} overrides of the deck's sph.params. out: the output directory (default: no files).
steps: stop each run after this many steps. threads: engine threads of this call. sandbox: run it in the
sandbox. max_particles, max_memory (MB): the bounds the deck's bodies are estimated against before they
are filled (0: not given; without either, half of the machine's memory). fields: True (all), False, or a list of names. functions: {name: callable}, called by the deck as
sph.host.name(...). on_step: a callable(view) at the end of every `every`-th step. source: the deck's text
(then `deck` is its name in messages). Raises sphlua.DeckError (DeckOptionError, DeckRunError, ...) with
the message the sphlua executable prints.)");
}
