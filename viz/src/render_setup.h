#pragma once
// Renderer settings shared by the widget and the offscreen view, so that
// both draw the same frame.
class vtkRenderWindow;
class vtkRenderer;

namespace viz {

/// Depth peeling for the translucent sigma surfaces (correct blending with
/// the trajectories inside them, whatever the draw order).
void configureRenderer(vtkRenderer* ren, vtkRenderWindow* win);

/// Interactive frames (camera moving) skip depth peeling; still frames use it.
void setInteractiveQuality(vtkRenderer* ren, bool interactive);

} // namespace viz
