#include "hvStepQuadrature.h"

#include <cmath>

namespace hv
{

StepNodes StepNodes::exact(double tau)
{
  if (!(tau > 0.0))
  {
    return StepNodes();
  }
  // J_k = integral of u^k exp(-tau u) over [0, 1], k = 0..3; the moments of W are J_k / J_0.
  double j[4];
  if (tau < 2.0)
  {
    // J_k = sum over n of (-tau)^n / (n! (n + k + 1)): alternating, its terms below 2^n / n!.
    for (int k = 0; k < 4; ++k)
    {
      double term = 1.0; // (-tau)^n / n!
      double sum = 0.0;
      for (int n = 0; n < 40; ++n)
      {
        sum += term / (n + k + 1);
        term *= -tau / (n + 1);
      }
      j[k] = sum;
    }
  }
  else
  {
    // J_0 = (1 - e) / tau, J_k = (k J_(k-1) - e) / tau with e = exp(-tau): each step multiplies
    // an error by k / tau <= 3/2.
    const double e = std::exp(-tau);
    j[0] = -std::expm1(-tau) / tau;
    for (int k = 1; k < 4; ++k)
    {
      j[k] = (k * j[k - 1] - e) / tau;
    }
  }
  const double m1 = j[1] / j[0];
  const double m2 = j[2] / j[0];
  const double m3 = j[3] / j[0];
  // The monic orthogonal polynomial of degree 2, u^2 + b u + c: orthogonal to 1 and u under W.
  const double b = (m1 * m2 - m3) / (m2 - m1 * m1);
  const double c = -m2 - b * m1;
  const double root = std::sqrt(std::max(b * b - 4.0 * c, 0.0));
  const double front = 0.5 * (-b - root);
  const double back = 0.5 * (-b + root);
  StepNodes nodes;
  nodes.mean = static_cast<float>(m1);
  nodes.front = static_cast<float>(front);
  nodes.back = static_cast<float>(back);
  nodes.frontWeight = static_cast<float>((back - m1) / (back - front));
  return nodes;
}

StepQuadrature::StepQuadrature()
{
  for (int i = 0; i <= Range * PerUnit; ++i)
  {
    this->Nodes[i] = StepNodes::exact(static_cast<double>(i) / PerUnit);
  }
}

const StepQuadrature& StepQuadrature::instance()
{
  static const StepQuadrature table;
  return table;
}

} // namespace hv
