// The text of every figure: black Arial at a size in pixels, and a fit of a line to a width.
#pragma once

#include <string>

class vtkTextProperty;

namespace conepen::render {

// Black Arial of `size_px` pixels, no italics or shadow.
void style_text(vtkTextProperty* text, double size_px, bool bold = false);

// Lowers the font size of `text` until `line` is at most `max_px` wide, down to 60 % of the size
// it had: a long run name would otherwise run off both sides of an image. Widths are measured
// with VTK's FreeType renderer at the render window's 72 dpi.
void fit_text_width(vtkTextProperty* text, const std::string& line, double max_px);

}  // namespace conepen::render
