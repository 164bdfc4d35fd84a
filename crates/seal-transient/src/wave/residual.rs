//! The collocation residual of the travelling wave (docs/theory.md §7, §8,
//! §9, §14, §15): the fin flows at every point, then per cavity its mass
//! and energy rows, the honeycomb cells' exchange and, at ND ≠ 0, the
//! fluxes along the cavity and the momentum row.

use super::Wave;
use crate::two_fin::derivative;
use crate::{TransientError, cavity_sources};
use std::f64::consts::PI;

impl Wave {
    /// The scaled collocation residual of `x` into `r`, and W (J).
    pub(super) fn residual(&self, x: &[f64], r: &mut [f64]) -> Result<f64, TransientError> {
        let (m, nc) = (self.m, self.nc);
        let (g, cp, w) = (self.gamma, self.cp, self.w);
        let (flow, temp) = self.fin_flows(x)?;
        let mut work = 0.0;
        let (mut f, mut df) = (vec![0.0; m], vec![0.0; m]);
        let dx = |f: &[f64], out: &mut [f64]| derivative(&self.d, m, f, out);
        for k in 0..nc {
            let b = k * self.block();
            let (rho_bar, p_bar) = (self.rho_bar[k], self.p_bar[k]);
            let v0 = self.vol0[k];
            let vol = &self.vol[k * m..(k + 1) * m];
            let dvol = &self.dvol[k * m..(k + 1) * m];
            let mass_scale = w * rho_bar * v0;
            let energy_scale = w * p_bar * v0 / (g - 1.0);
            let sources: Vec<(f64, f64)> = (0..m)
                .map(|i| {
                    let (_, p, _) = self.state(x, k, i);
                    let t_in = if k == 0 { self.t0 } else { temp[(k - 1) * m + i] };
                    cavity_sources(flow[k * m + i], t_in, flow[(k + 1) * m + i], temp[k * m + i], cp, p, w * dvol[i])
                })
                .collect();
            // ∂(ρV)/∂t: ω d(ρV − ρ̄V̄)/dξ (the constant taken out first, so
            // that rounding is that of the oscillation).
            for i in 0..m {
                let (rho, _, _) = self.state(x, k, i);
                f[i] = rho * vol[i] - rho_bar * v0;
            }
            dx(&f, &mut df);
            for i in 0..m {
                r[b + i] = w * df[i] - sources[i].0;
            }
            for i in 0..m {
                let (_, p, _) = self.state(x, k, i);
                f[i] = (p * vol[i] - p_bar * v0) / (g - 1.0);
            }
            dx(&f, &mut df);
            for i in 0..m {
                r[b + m + i] = w * df[i] - sources[i].1;
            }
            if self.cells[k] > 0.0 {
                self.cell_rows(x, k, &temp, r, (&mut f, &mut df));
            }
            if self.with_v {
                self.swirl_rows(x, k, &flow, r, (&mut f, &mut df));
            }
            for i in 0..m {
                r[b + i] /= mass_scale;
                r[b + m + i] /= energy_scale;
                let (_, p, _) = self.state(x, k, i);
                work += (p - p_bar) * dvol[i];
            }
        }
        Ok(4.0 * PI * PI * self.radius * work / m as f64)
    }

    /// Every fin's flow at every point (fin j from the region upstream,
    /// `flow[j m + i]`) and every cavity's temperature (`temp[k m + i]`).
    ///
    /// # Errors
    /// A cavity state that is not physical, or a fin whose flow reverses.
    fn fin_flows(&self, x: &[f64]) -> Result<(Vec<f64>, Vec<f64>), TransientError> {
        let (m, nc, nf) = (self.m, self.nc, self.nf);
        let (rg, w) = (self.r_gas, self.w);
        let mut flow = vec![0.0; nf * m];
        let mut temp = vec![0.0; nc * m];
        for i in 0..m {
            let (mut p_up, mut t_up) = (self.p0, self.t0);
            for j in 0..nf {
                let (p_dn, t_dn) = if j < nc {
                    let (rho, p, _) = self.state(x, j, i);
                    if !(rho.is_finite() && p.is_finite() && rho > 0.0) {
                        return Err(TransientError::Diverged { time: i as f64 / m as f64 * 2.0 * PI / w });
                    }
                    (p, p / (rho * rg))
                } else {
                    (self.pe, t_up)
                };
                if p_up.partial_cmp(&p_dn) != Some(std::cmp::Ordering::Greater) {
                    return Err(TransientError::ReverseFlow {
                        time: i as f64 / m as f64 * 2.0 * PI / w,
                        pressure: p_dn,
                    });
                }
                let rt = if self.exit_temperature { rg * t_up } else { rg * self.t0 };
                flow[j * m + i] = self.gap[j * m + i] * p_up * self.orifice.f(p_up / p_dn).unwrap_or(0.0) / rt.sqrt();
                if j < nc {
                    temp[j * m + i] = t_dn;
                }
                (p_up, t_up) = (p_dn, t_dn);
            }
        }
        Ok((flow, temp))
    }

    /// Cavity k's honeycomb cells (docs/theory.md §15) added to its mass and
    /// energy rows: gas at the cavity's pressure with the density
    /// ρ̄ (p/p̄)^(1/n) in the volume V_h, swept by the land:
    /// ṁ_h = ω_land d(V_h ρ_h)/dξ, filling with the cavity's enthalpy and
    /// emptying with the cells'. `buffers` are two scratch rows of m.
    fn cell_rows(&self, x: &[f64], k: usize, temp: &[f64], r: &mut [f64], buffers: (&mut [f64], &mut [f64])) {
        let (m, b) = (self.m, k * self.block());
        let (rho_bar, p_bar) = (self.rho_bar[k], self.p_bar[k]);
        let (f, df) = buffers;
        let n = self.cell_index;
        let rho_h = |p: f64| rho_bar * (p / p_bar).powf(1.0 / n);
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.cells[k] * (rho_h(self.state(x, k, i).1) - rho_bar);
        }
        derivative(&self.d, m, f, df);
        for i in 0..m {
            let (_, p, _) = self.state(x, k, i);
            let into = self.w * self.land_rate[k] * df[i];
            let t_x = if into > 0.0 { temp[k * m + i] } else { p / (rho_h(p) * self.r_gas) };
            r[b + i] += into;
            r[b + m + i] += into * self.cp * t_x;
        }
    }

    /// Cavity k's rows at ND ≠ 0 (the velocity unknowns): the mass and
    /// energy fluxes along the cavity added to its mass and energy rows,
    /// and its momentum row (with λ_k's mean row where the mean is held).
    /// `buffers` are two scratch rows of m.
    fn swirl_rows(&self, x: &[f64], k: usize, flow: &[f64], r: &mut [f64], buffers: (&mut [f64], &mut [f64])) {
        let (m, b, g, w) = (self.m, k * self.block(), self.gamma, self.w);
        let (rho_bar, p_bar, u) = (self.rho_bar[k], self.p_bar[k], self.swirl[k]);
        let (v0, vol) = (self.vol0[k], &self.vol[k * m..(k + 1) * m]);
        let (f, df) = buffers;
        let dx = |f: &[f64], out: &mut [f64]| derivative(&self.d, m, f, out);
        let kz = self.kappa[k];
        // Mass flux ρvV.
        for i in 0..m {
            let (rho, _, v) = self.state(x, k, i);
            f[i] = rho * v * vol[i] - rho_bar * u * v0;
        }
        dx(f, df);
        for i in 0..m {
            r[b + i] += kz * df[i];
        }
        // Energy flux: ρ v c_p T V = γ/(γ−1) p v V at U = 0; the
        // internal-energy form p v V/(γ−1) + p ∂(vV)/∂z otherwise.
        let flux = if u == 0.0 { g / (g - 1.0) } else { 1.0 / (g - 1.0) };
        for i in 0..m {
            let (_, p, v) = self.state(x, k, i);
            f[i] = flux * (p * v * vol[i] - p_bar * u * v0);
        }
        dx(f, df);
        for i in 0..m {
            r[b + m + i] += kz * df[i];
        }
        if u != 0.0 {
            for i in 0..m {
                let (_, _, v) = self.state(x, k, i);
                f[i] = v * vol[i] - u * v0;
            }
            dx(f, df);
            for i in 0..m {
                let (_, p, _) = self.state(x, k, i);
                r[b + m + i] += p * kz * df[i];
            }
        }
        // Momentum: ω dv/dξ + v κ dv/dξ + κ (dp/dξ)/ρ = exchange + λ_k.
        let mut dv = vec![0.0; m];
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.state(x, k, i).2 - u;
        }
        dx(f, &mut dv);
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.state(x, k, i).1 - p_bar;
        }
        dx(f, df);
        let lambda = if self.hold_mean { x[b + 3 * m] * w * self.a_c } else { 0.0 };
        for i in 0..m {
            let (rho, _, v) = self.state(x, k, i);
            let exchange = if self.throughflow {
                let upstream = if k == 0 { 0.0 } else { self.state(x, k - 1, i).2 - self.swirl[k - 1] };
                -flow[k * m + i] / (rho * vol[i]) * ((v - u) - self.inflow[k] * upstream)
            } else {
                0.0
            };
            r[b + 2 * m + i] = (w * dv[i] + v * kz * dv[i] + kz * df[i] / rho - exchange - lambda) / (w * self.a_c);
        }
        if self.hold_mean {
            r[b + 3 * m] = (0..m).map(|i| x[b + 2 * m + i]).sum::<f64>() / m as f64;
        }
    }
}
