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

namespace viz {

void setInteractiveQuality(vtkRenderer* ren, bool interactive)
{
    // Depth peeling costs about half of a frame on llvmpipe; while the
    // camera moves, plain blending (the surface drawn after the opaque
    // lines) looks nearly the same.
    ren->SetUseDepthPeeling(interactive ? 0 : 1);
}

} // namespace viz
