// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/OsmesaRenderer.h>

namespace p2pvs
{

//! One capture: the ideal render and what the sensor reports from it.
struct D435Capture {
  IdealFrame ideal;
  DepthImage depth;
};

//! A D435 looking at a scene: the renderer and the sensor model in one object.
class SimulatedD435
{
public:
  SimulatedD435(const Scene &scene, const CameraModel &camera = d435Camera(), const D435Settings &settings = {})
      : m_renderer(scene, camera), m_model(camera, settings)
  {
  }

  void capture(const vpHomogeneousMatrix &wMc, D435Capture &out, bool withColour = true)
  {
    m_renderer.render(wMc, out.ideal, withColour);
    m_model.apply(out.ideal, out.depth);
  }
  D435Capture capture(const vpHomogeneousMatrix &wMc, bool withColour = true)
  {
    D435Capture c;
    capture(wMc, c, withColour);
    return c;
  }

  OsmesaRenderer &renderer() { return m_renderer; }
  D435Model &model() { return m_model; }

private:
  OsmesaRenderer m_renderer;
  D435Model m_model;
};

} // namespace p2pvs
