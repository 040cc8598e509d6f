#pragma once
// The pieces of the Python extension `stokeslux._stokeslux`; the package around it
// (src/python/stokeslux/) is what users import.

#include <pybind11/pybind11.h>

namespace stokeslux::python {

// load_scene, load_scene_text and run: scene files and runs (scene_binding.cpp).
void bind_scene(pybind11::module_& m);
// fresnel, fresnel_transmission and the Mueller matrices of polarizing elements
// (optics_binding.cpp).
void bind_optics(pybind11::module_& m);

}  // namespace stokeslux::python
