// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <p2pvs/devices/D435Constants.h>
#include <p2pvs/sim/CameraModel.h>

namespace p2pvs
{

//! The D435 depth modes (docs/d435.md#depth-modes-and-intrinsics). 1280x720 intrinsics are the 848x480 ones scaled.
enum class D435Mode { Depth848x480, Depth640x480, Depth1280x720 };

CameraModel d435Camera(D435Mode mode = D435Mode::Depth848x480);

//! The angle term added to the axial noise (docs/d435.md#noise-and-incidence-angle).
enum class AngleNoise {
  None,   //!< none: Intel's law alone (the default)
  Nguyen, //!< Nguyen, Izadi and Lovell 2012's term, 0.0001 / sqrt(z) theta^2 / (pi/2 - theta)^2 m
  Ahn     //!< Ahn et al. 2019's term (a D435), 0.022 z^1.5 theta / (pi/2 - theta)^2 m
};

//! The largest incidence (rad) the angle terms were fitted to (Nguyen et al. 2012: 10 to 60 degrees); beyond it the
//! model holds the term at its value there (docs/d435.md#noise-and-incidence-angle).
constexpr double kAngleLawMaxIncidence = 60.0 * 3.14159265358979323846 / 180.0;

//! Every effect can be switched off, leaving the ideal depth in 1 mm steps.
struct D435Settings {
  double minRange = d435::kMinRange; //!< m; nearer measurements read 0
  double maxRange = d435::kMaxRange; //!< m; farther ones read 0
  double baseline = d435::kBaseline; //!< m; the right imager sits at +baseline along x_c
  double subpixel = d435::kSubpixel; //!< px, RMS disparity error: sigma_z = z^2 subpixel / (fx baseline)
  bool noise = true;                 //!< axial Gaussian noise
  bool leftBand = true;              //!< no depth where the right imager's field of view does not reach (left edge)
  bool stereoShadow = true;          //!< no depth where the right imager's view is blocked by a nearer surface
  //! Foreground fattening across depth edges, into the stereo shadow too: a pixel without a match of its own (in the
  //! shadow, or at grazing incidence) within smearRadius of a clearly nearer surface reads that surface
  //! (docs/d435.md#edge-smearing).
  bool edgeSmearing = false;
  int smearRadius = 1;     //!< px
  double smearJump = 0.02; //!< m; a neighbour this much nearer counts as foreground
  //! Flying pixels: this fraction of the pixels at a depth discontinuity (a 4-neighbour nearer or farther by more
  //! than flyingJump) read a depth drawn uniformly between their own surface's and that neighbour's, as a stereo
  //! matcher's window straddling both surfaces does (docs/d435.md#flying-pixels). 0: none (the default).
  double flyingFraction = 0;
  double flyingJump = 0.02; //!< m
  //! The matcher's subpixel step (px): the disparity fx B / z, noise included, is rounded to a multiple of it, as the
  //! D4's 1/32 px (docs/d435.md#disparity-and-depth-steps). 0: no rounding (the default).
  double disparityStep = 0;
  //! m per unit of the 16-bit output (librealsense's depth_units): d435::kDepthUnit, 1 mm (the default), or e.g.
  //! 0.1 mm as users set it at close range. DepthImage::mm then holds depth in this unit.
  double depthUnit = d435::kDepthUnit;
  /*!
    An angle term added to the axial RMS noise, a function of the depth and of the incidence angle theta between the
    surface normal and the line of sight. Needs the ideal frame's normals (OsmesaRenderer::setSurfaceLayers; a frame
    without them is a std::invalid_argument). None: none (the default).
  */
  AngleNoise angleNoise = AngleNoise::None;
  /*!
    With an angle term: the incidence (rad) beyond which a pixel that reads its own surface has no depth, as a
    stereo matcher mostly returns none on a surface seen that obliquely (docs/d435.md#noise-and-incidence-angle;
    an assumption). Between the laws' last fitted angle (kAngleLawMaxIncidence, 60 degrees) and this limit the term
    is held at its value there. At or beyond pi/2: never. Unused without an angle term.
  */
  double grazingLimit = 75.0 * 3.14159265358979323846 / 180.0;
  /*!
    The material layer: each pixel's surface material (IdealFrame::material, ::normal) drops it or gives it a wrong
    depth with the probabilities of its Material at the angle between the normal and the projector-camera bisector
    (docs/d435.md#materials). Needs the ideal frame's surface layers. false: off (the default); SimulatedD435 turns
    it on for a scene with a material other than matte (hasActiveMaterial).
  */
  bool materialLayer = false;
  double projectorOffset = 0.5 * d435::kBaseline; //!< m along x_c from the left imager to the IR projector
  //! True when the model needs the renderer's surface layers (normals and materials).
  bool needsSurfaceLayers() const { return angleNoise != AngleNoise::None || materialLayer; }
  std::uint64_t seed = 1; //!< same seed, same frames
};

//! Depth in millimetres (librealsense's unit, 0 = invalid), row-major, top row first.
struct DepthImage {
  unsigned int width = 0, height = 0;
  std::vector<std::uint16_t> mm;
  //! The pixels the sensor model computed; every other pixel reads 0. Unset: the whole image.
  std::optional<ImageWindow> window;
  std::uint16_t at(unsigned int u, unsigned int v) const { return mm[static_cast<size_t>(v) * width + u]; }
};

//! Which frame of the sensor's noise an output is.
enum class NoiseFrame {
  Next, //!< a new frame: new noise
  Same  //!< the last frame again, with the same noise at every pixel (e.g. the full frame after its window)
};

//! Pixels of ideal depth needed on each side of a window for the sensor model's output on it to be exact.
struct ImageMargins {
  unsigned int left = 0, right = 0, top = 0, bottom = 0;
};

/*!
  Turns ideal depth into what a D435 reports.

  The noise of pixel (u, v) in frame k is a function of the seed, k and the pixel alone: frame k of a model is the
  same for the same seed and the same inputs, and a window of a frame reads what the whole frame reads there.
  Each apply() with NoiseFrame::Next is the next frame; reseed() starts again from frame 0.

  The model can be computed on a window of the image only (a detector's search window), from ideal depth rendered
  on that window grown by margins(): the output inside the window is then the same, pixel for pixel, as the whole
  frame's. The stereo shadow looks right along the row for nearer surfaces; it reaches fx B (1 / z_near - 1 / z)
  pixels, and the right margin is taken as fx B / minRange (plus the smearing radius with smearing, which reads
  the shadow round the window): a surface nearer than minRange (which the sensor cannot measure itself) further
  right than that from the window is the one case in which the window is not shadowed as the frame is.
*/
class D435Model
{
public:
  D435Model(const CameraModel &camera, const D435Settings &settings = {});

  //! The whole frame, as the next frame.
  void apply(const IdealFrame &ideal, DepthImage &out);
  DepthImage apply(const IdealFrame &ideal);
  /*!
    Only the pixels of window (clipped to the image); 0 elsewhere. ideal must hold the ideal depth on at least
    requiredRegion(window) (std::invalid_argument otherwise), and 0 or anything elsewhere. out's storage is reused:
    only its previous window is cleared. NoiseFrame::Same before any frame is a std::logic_error.
  */
  void apply(const IdealFrame &ideal, const ImageWindow &window, DepthImage &out, NoiseFrame frame = NoiseFrame::Next);

  //! How much ideal depth around a window the output on it depends on (from baseline, minRange and smearing).
  ImageMargins margins() const;
  //! window grown by margins(), clipped to the image: the region to render for a windowed frame.
  ImageWindow requiredRegion(const ImageWindow &window) const;

  //! Axial RMS noise (m) at depth z (m), Intel's model.
  double sigma(double z) const;
  //! Axial RMS noise (m) at depth z (m) on a surface at incidence theta (rad): sigma(z) plus the angle term (held at
  //! its kAngleLawMaxIncidence value beyond it; a pixel beyond D435Settings::grazingLimit has no depth at all).
  double sigma(double z, double theta) const;
  const D435Settings &settings() const { return m_settings; }
  const CameraModel &camera() const { return m_camera; }
  //! Frames produced since the seed was set.
  std::uint64_t frames() const { return m_frames; }
  //! Starts again from frame 0 of the given seed's noise.
  void reseed(std::uint64_t seed);

private:
  CameraModel m_camera;
  D435Settings m_settings;
  std::uint64_t m_seedKey = 0;
  std::uint64_t m_frames = 0;
  // Per-row and per-window work space, kept between frames: no allocation once the largest window was seen.
  std::vector<double> m_uRight;
  std::vector<std::uint8_t> m_shadowed;
  std::vector<float> m_rowMin, m_smeared, m_flying, m_surface, m_extraSigma;
  std::vector<std::uint8_t> m_unmatched; // with smearing: the pixels round the window without a match (D435Model.cpp)
  // The material layer's and the angle term's tables, over sqrt(1 - cos theta) (D435Model.cpp).
  struct SurfaceTables {
    std::shared_ptr<const std::vector<Material>> materialsFor; // the materials the rows were made for
    std::vector<float> drop, dropOrWrong, angleFactor;
    std::vector<std::uint8_t> active;
  };
  SurfaceTables m_tables;
};

} // namespace p2pvs
