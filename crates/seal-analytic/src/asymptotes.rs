//! The asymptotes of the auxiliary functions and stability limits
//! (docs/theory.md §4–§6, the paper's discussion of Figs. 2, 4, 5 and 8).
//! Arguments are assumed valid (h′ ≥ 1, γ > 1, Ω > 0).

/// Ω̂ ≈ 1 + Ω⁻² (γ−1)/γ² for Ω ≫ 1 (the paper, after Eq. 31).
pub fn omega_hat_large_omega(omega: f64, gamma: f64) -> f64 {
    1.0 + (gamma - 1.0) / (gamma * gamma * omega * omega)
}

/// Ω̂(0) = γ.
pub fn omega_hat_zero(gamma: f64) -> f64 {
    gamma
}

/// α → (γ−1)/(γh′) as Ω → ∞ (about 0.11 for choked seals).
pub fn alpha_infinity(h_prime: f64, gamma: f64) -> f64 {
    (gamma - 1.0) / (gamma * h_prime)
}

/// ẽh′_eff/ẽh′ → 1/γ as Ω → 0.
pub fn eh_eff_ratio_zero(gamma: f64) -> f64 {
    1.0 / gamma
}

/// ẽh′_eff/ẽh′ → 1 + (γ−1)/(γh′) as Ω → ∞.
pub fn eh_eff_ratio_infinity(h_prime: f64, gamma: f64) -> f64 {
    1.0 + alpha_infinity(h_prime, gamma)
}

/// The ND = 0 critical ẽh′ of the higher-order model as Ω → 0: −γ.
pub fn eh_critical_zero_omega(gamma: f64) -> f64 {
    -gamma
}

/// The ND = 0 critical ẽh′ of the higher-order model as Ω → ∞:
/// −(1 + (γ−1)/(γh′))⁻¹ (−0.897 at h′ = 2.5, −0.899 at h′ = 2.553).
pub fn eh_critical_infinite_omega(h_prime: f64, gamma: f64) -> f64 {
    -1.0 / eh_eff_ratio_infinity(h_prime, gamma)
}
