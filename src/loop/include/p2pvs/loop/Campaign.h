// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <p2pvs/loop/MountError.h>
#include <p2pvs/loop/ParallelFor.h>
#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/ServoLoop.h>
#include <p2pvs/loop/StartVisibility.h>
#include <p2pvs/loop/Viewpoint.h>

namespace p2pvs
{

//! Where a campaign's starts are drawn from.
enum class CampaignRegion {
  Grid,    //!< uniformly over the box of d, l, theta, phi (the scan's grid)
  Visible, //!< the same box, but only the starts StartVisibility says the camera sees (drawn again until one is)
};

//! "grid" or "visible".
const char *toString(CampaignRegion region);

//! How a campaign's random starts are drawn (the `campaign` section of a servo config). Angles in radians inside.
struct CampaignSpec {
  int runs = 100;           //!< number of runs of the whole campaign (indices 0 ... runs - 1, before sharding)
  unsigned int seed = 1000; //!< run i uses seed + i, whatever the shard or thread
  std::array<double, 2> d = {0.3, 1.2};                                      //!< m, camera-to-hole distance along z_h
  std::array<double, 2> l = {0.0, 0.45};                                     //!< m, along x_h
  std::array<double, 2> theta = {-0.17453292519943295, 0.17453292519943295}; //!< about the camera's y
  std::array<double, 2> phi = {-0.17453292519943295, 0.17453292519943295};   //!< about the camera's x
  int threads = 0;                                                           //!< 0: every core
  CampaignRegion region = CampaignRegion::Grid; //!< the whole box, or its visible starts only
  StartVisibility visibility;                   //!< what "visible" means, for CampaignRegion::Visible
  //! Each run's true camera mount drawn off the believed cMt (`mount_error`, seeded per run); zero: as believed.
  MountErrorSpread mountError;
  //! m: each run's part is believed off its true pose by a translation drawn uniformly within +-this along each axis
  //! of the part's frame (drawFixtureError); 0 with fixtureErrorRotation 0: the run's fixture as configured.
  double fixtureErrorTranslation = 0.0;
  double fixtureErrorRotation = 0.0; //!< rad: and a rotation vector drawn within +-this along each axis
};

/*!
  The believed part pose's error of run `index` (FixtureSpec::error), drawn from its seed alone, on a stream of its
  own (the start's draws are unchanged); identity when the campaign draws none.
*/
vpHomogeneousMatrix drawFixtureError(const CampaignSpec &campaign, int index);

/*!
  The run's fixture with the campaign's drawn error: the detector is told the part's holes, with a tolerance that
  covers the box the error is drawn in (sqrt(3) times its half-widths).
*/
FixtureSpec campaignFixture(const FixtureSpec &fixture, const CampaignSpec &campaign, int index);

//! One row of runs.csv.
struct CampaignRow {
  int index = 0;                    //!< the run's index in the campaign, from 0
  unsigned int seed = 0;            //!< the run's seed: CampaignSpec::seed + index
  Viewpoint start;                  //!< the start drawn from that seed (drawStart)
  std::string status;               //!< ServoSummary::status, or "error: ..." when the run could not be set up
  bool converged = false;           //!< max|e| stayed under the servo's tolerance until the end
  std::optional<double> tConverged; //!< s after the servo starts
  double finalErrorMax = 0;         //!< m
  double maxVNorm = 0;              //!< m/s
  double maxWNorm = 0;              //!< deg/s
  double maxAccNorm = 0;            //!< m/s^2
  double maxAngAccNorm = 0;         //!< deg/s^2
  int limitViolations = 0;          //!< cycles whose command was over a speed (or acceleration) cap
  double finalLateralMm = 0;        //!< mm, the tool's true lateral error at the end (ServoSummary's)
  double finalAxisDeg = 0;          //!< deg, its true axis error at the end (ServoSummary's)
  //! The run's drawn camera mount error, with campaign.mount_error.
  std::optional<MountErrorDraw> mount;
  //! The run's drawn error of the part's believed pose (FixtureSpec::error), with campaign.fixture_error_mm/_deg.
  std::optional<vpHomogeneousMatrix> fixtureError;
  //! The declared hole whose mouth is nearest the tool's final true axis (declaredHoleNearestAxis); -1: no run.
  int alignedHole = -1;             // not in runs.csv (its name is): -1 when read back
  std::string alignedHoleName;      //!< its name (the part's, or "hole N")
  double alignedHoleDistanceMm = 0; //!< mm, that mouth's distance from the tool's final axis
  bool wrongHole = false;           //!< that hole is not the target: the run aligned with another hole
};

/*!
  The camera mount error of run `index` (drawn from its seed alone, apart from its start's draws) and what it costs
  on `servo`'s cell; empty when the campaign draws none.
*/
std::optional<MountErrorDraw> campaignMountError(const RunSpec &servo, const CampaignSpec &campaign, int index);

/*!
  The start of run `index`: drawn from its own seed only. In the visible region the draws from that seed go on
  until one is visible (a run's start still depends on its index alone, whatever the shard); a region with no
  visible start in 10000 draws is an error (std::runtime_error).
*/
Viewpoint drawStart(const CampaignSpec &campaign, int index);

/*!
  The loop a run goes through: IdealKinematicLoop (the ideal camera and the kinematic robot, without per-cycle
  records) when this is true, else ServoLoop (any camera and robot, and every run that writes a log). The two agree
  to rounding (test_ideal_kinematic_loop), so a replay with its log gives the campaign's row.
*/
bool runsOnIdealKinematicLoop(const RunSpec &servo, bool withLog);
//! That loop's name in summary.json's `engine`: "ideal_kinematic" or "servo_loop".
const char *campaignEngine(const RunSpec &servo, bool withLog);

/*!
  Runs one seeded servo run; `onCycle` sees every cycle (a replay writes its log from it). Once `stop` is set the
  run is abandoned within a cycle (RunInterrupted); a run on the ideal kinematic loop, a few milliseconds long, ends.
*/
CampaignRow runCampaignRun(const RunSpec &servo, const CampaignSpec &campaign, int index,
                           const std::function<void(const CycleRecord &)> &onCycle = {},
                           ServoSummary *summary = nullptr, const std::atomic<bool> *stop = nullptr);

/*!
  Runs the campaign's runs `indices` on a pool of threads. Returns the rows of the runs that finished, in the order of
  `indices`: all of them, unless hooks.stop was set. A run that cannot be set up (e.g. a start with no IK solution)
  is a finished row whose status says why.
*/
std::vector<CampaignRow> runCampaignRuns(const RunSpec &servo, const CampaignSpec &campaign,
                                         const std::vector<int> &indices, int threads,
                                         const BatchHooks<CampaignRow> &hooks = {});

//! Runs [first, last) on a pool of threads; `progress(done, total)` is called from the pool, serialised.
std::vector<CampaignRow> runCampaignRange(const RunSpec &servo, const CampaignSpec &campaign, int first, int last,
                                          int threads, const std::function<void(int, int)> &progress = {});

//! The K-th of N contiguous slices of [0, runs): [first, last). K counts from 1.
std::pair<int, int> shardRange(int runs, int k, int n);

} // namespace p2pvs
