#include "render_setup.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace viz {

void configureRenderer(vtkRenderer* ren, vtkRenderWindow* win)
{
    win->SetAlphaBitPlanes(1);
    win->SetMultiSamples(0);
    ren->SetUseDepthPeeling(1);
    ren->SetMaximumNumberOfPeels(6);
    ren->SetOcclusionRatio(0.0);
}

} // namespace viz
