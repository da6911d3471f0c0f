// SPDX-License-Identifier: GPL-2.0-or-later
// p2pvs in a ViSP servo loop: the paper's experiment with a tool that moves exactly as commanded.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpRzyxVector.h>
#include <visp3/vs/vpServo.h>

#include <p2pvs/features/vpBetaSaturation.h>
#include <p2pvs/features/vpFeaturePointToPlane.h>

int main()
{
  const double tau = 0.004;                              // control period, s
  const vpHomogeneousMatrix cdMh(0, 0.15, 0.6, 0, 0, 0); // the hole where the camera should see it
  const vpHomogeneousMatrix cMt(0, 0.15, 0, 0, 0, 0);    // the tool in the camera frame
  // The hole as your detector measures it: here the paper's start, (x, y, z, a, b, c) = (0.11, 0.005, 0.9, 0, 8, 27).
  vpHomogeneousMatrix cMh(vpTranslationVector(0.11, 0.005, 0.9),
                          vpRotationMatrix(vpRzyxVector(0, vpMath::rad(8), vpMath::rad(27))));

  vpFeaturePointToPlane s; // s = (e11, e12, e21, e22, e13), s* = 0
  s.buildFrom(cMh, cdMh);
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe); // control the tool frame: cVe = cVt, eJe = I
  task.set_cVe(vpVelocityTwistMatrix(cMt));
  vpMatrix eJe;
  eJe.eye(6);
  task.set_eJe(eJe);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(1.0); // the raw correction -(L cVt)^+ e; the beta policy scales and caps it
  task.addFeature(s);
  vpBetaSaturation beta(tau, 0.05, vpMath::rad(40), 0.001, 0.001); // v_max, w_max, beta'_p, beta'_r

  for (int k = 0; k < 12500; ++k) { // 50 s
    s.buildFrom(cMh, cdMh);
    const vpColVector v = beta.twist(task.computeControlLaw()); // tool twist for this cycle, m/s and rad/s
    // Send v to the robot. Here the tool moves exactly as commanded and the camera follows it:
    const vpHomogeneousMatrix cOldMcNew = cMt * vpExponentialMap::direct(v, tau) * cMt.inverse();
    cMh = cOldMcNew.inverse() * cMh;
  }
  double e = 0;
  for (unsigned int i = 0; i < s.dimension_s(); ++i)
    e = std::max(e, std::fabs(s[i]));
  std::cout << "max|e| after 50 s: " << e << " m" << std::endl;
  return e < 1e-4 ? 0 : 1;
}
