#pragma once
// Derivatives of a curve or scalar function of the edge parameter u at one end, [f, f', f'',
// f''', f''''], and the Leibniz rule that gives the derivatives of products such as
// R = r I' + s T (seed 000, Eq. 13-14) from those of the factors. Entries a stage has not
// determined yet are NaN, so a formula that reaches them shows it.
#include <Eigen/Core>
#include <array>
#include <limits>

#include "spline/binomial.hpp"

namespace meshspline::coons {

inline constexpr int kEndJetOrder = 4;

template <class Value>
using EndJet = std::array<Value, kEndJetOrder + 1>;

using ScalarEndJet = EndJet<double>;
using VectorEndJet = EndJet<Eigen::Vector3d>;

inline ScalarEndJet undetermined_scalar_jet() {
  ScalarEndJet jet;
  jet.fill(std::numeric_limits<double>::quiet_NaN());
  return jet;
}

inline VectorEndJet undetermined_vector_jet() {
  VectorEndJet jet;
  jet.fill(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  return jet;
}

// A halfedge's edge parameter t runs from its tail (t = 0) to its head, while each vertex's jet
// is in the parameter u with the vertex at u = 1: t = 1 - u at the tail. So the k-th derivative
// in t of a quantity with the sign `sign` in the edge's frame is sign * (-1)^k jet[k] at the
// tail and sign * jet[k] at the head. The map is its own inverse.
inline double edge_parameter_sign(bool at_tail, double sign, int k) {
  return (at_tail && k % 2 == 1) ? -sign : sign;
}

// (f')^(k) = f^(k+1); the top entry becomes undetermined.
template <class Value>
EndJet<Value> derivative(const EndJet<Value>& jet) {
  EndJet<Value> result;
  for (int k = 0; k < kEndJetOrder; ++k) result[k] = jet[k + 1];
  result[kEndJetOrder] = jet[kEndJetOrder] * std::numeric_limits<double>::quiet_NaN();
  return result;
}

// (f g^(shift))^(k) = sum_m binomial(k, m) f^(m) g^(k-m+shift) alone; undetermined where it
// needs an entry beyond the jet (k + shift > kEndJetOrder).
template <class Value>
Value product_derivative(const ScalarEndJet& f, const EndJet<Value>& g, int shift, int k) {
  if (k + shift > kEndJetOrder) return g[0] * std::numeric_limits<double>::quiet_NaN();
  Value result = f[0] * g[k + shift];
  for (int m = 1; m <= k; ++m) result = result + spline::binomial(k, m) * f[m] * g[k - m + shift];
  return result;
}

// (f g)^(k) = sum_m binomial(k, m) f^(m) g^(k-m).
template <class Value>
EndJet<Value> product(const ScalarEndJet& f, const EndJet<Value>& g) {
  EndJet<Value> result;
  for (int k = 0; k <= kEndJetOrder; ++k) result[k] = product_derivative(f, g, 0, k);
  return result;
}

template <class Value>
EndJet<Value> operator+(const EndJet<Value>& f, const EndJet<Value>& g) {
  EndJet<Value> result;
  for (int k = 0; k <= kEndJetOrder; ++k) result[k] = f[k] + g[k];
  return result;
}

template <class Value>
EndJet<Value> operator*(double factor, const EndJet<Value>& f) {
  EndJet<Value> result;
  for (int k = 0; k <= kEndJetOrder; ++k) result[k] = factor * f[k];
  return result;
}

}  // namespace meshspline::coons
