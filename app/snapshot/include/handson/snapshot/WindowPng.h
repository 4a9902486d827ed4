#pragma once
// Writes what a VTK render window last rendered into a PNG file: the one place the scene view
// (handson-cli render, the GUI's screenshots) and the report's charts grab their pixels. VTK
// stays out of this header.

#include <string>

class vtkRenderWindow;

namespace handson {

/// Grabs `window`'s back buffer (after its last Render()) into `file`. Throws
/// std::runtime_error "`what`: cannot write `file`" when the PNG is not written.
void writeWindowPng(vtkRenderWindow* window, const std::string& file, const std::string& what);

}  // namespace handson
