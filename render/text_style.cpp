#include "text_style.hpp"

#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>

namespace conepen::render {

void style_text(vtkTextProperty* text, double size_px, bool bold) {
    text->SetFontFamilyToArial();
    text->SetFontSize(static_cast<int>(std::lround(size_px)));
    text->SetColor(0.0, 0.0, 0.0);
    text->SetBold(bold);
    text->SetItalic(false);
    text->SetShadow(false);
}

void fit_text_width(vtkTextProperty* text, const std::string& line, double max_px) {
    vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
    if (renderer == nullptr) return;
    const int start = text->GetFontSize();
    const int smallest = std::max(8, static_cast<int>(0.6 * start));
    for (int size = start; size > smallest; --size) {
        text->SetFontSize(size);
        int bbox[4];
        if (!renderer->GetBoundingBox(text, line, bbox, 72)) return;
        if (bbox[1] - bbox[0] <= max_px) return;
    }
    text->SetFontSize(smallest);
}

}  // namespace conepen::render
