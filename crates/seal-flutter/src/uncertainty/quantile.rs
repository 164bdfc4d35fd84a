//! Streaming quantiles in O(1) memory, so that a Monte Carlo run of any
//! size keeps a flat memory.

/// The P² streaming estimate of one quantile (Jain and Chlamtac 1985):
/// five markers, O(1) memory.
#[derive(Debug, Clone)]
pub(super) struct P2 {
    p: f64,
    q: [f64; 5],
    n: [f64; 5],
    want: [f64; 5],
    step: [f64; 5],
    count: usize,
}

impl P2 {
    pub(super) fn new(p: f64) -> Self {
        Self {
            p,
            q: [0.0; 5],
            n: [0.0, 1.0, 2.0, 3.0, 4.0],
            want: [0.0, 2.0 * p, 4.0 * p, 2.0 + 2.0 * p, 4.0],
            step: [0.0, p / 2.0, p, (1.0 + p) / 2.0, 1.0],
            count: 0,
        }
    }

    pub(super) fn add(&mut self, x: f64) {
        if self.count < 5 {
            self.q[self.count] = x;
            self.count += 1;
            if self.count == 5 {
                self.q.sort_by(f64::total_cmp);
            }
            return;
        }
        self.count += 1;
        let k = if x < self.q[0] {
            self.q[0] = x;
            0
        } else if x >= self.q[4] {
            self.q[4] = x;
            3
        } else {
            (0..4).find(|&i| x < self.q[i + 1]).unwrap_or(3)
        };
        for i in k + 1..5 {
            self.n[i] += 1.0;
        }
        for i in 0..5 {
            self.want[i] += self.step[i];
        }
        for i in 1..4 {
            let d = self.want[i] - self.n[i];
            if (d >= 1.0 && self.n[i + 1] - self.n[i] > 1.0) || (d <= -1.0 && self.n[i - 1] - self.n[i] < -1.0) {
                let s = d.signum();
                let (q0, q1, q2) = (self.q[i - 1], self.q[i], self.q[i + 1]);
                let (n0, n1, n2) = (self.n[i - 1], self.n[i], self.n[i + 1]);
                let parabolic = q1
                    + s / (n2 - n0) * ((n1 - n0 + s) * (q2 - q1) / (n2 - n1) + (n2 - n1 - s) * (q1 - q0) / (n1 - n0));
                self.q[i] = if q0 < parabolic && parabolic < q2 {
                    parabolic
                } else {
                    let j = if s > 0.0 { i + 1 } else { i - 1 };
                    q1 + s * (self.q[j] - q1) / (self.n[j] - n1)
                };
                self.n[i] += s;
            }
        }
    }

    pub(super) fn value(&self) -> Option<f64> {
        match self.count {
            0 => None,
            c if c < 5 => {
                let mut v = self.q[..c].to_vec();
                v.sort_by(f64::total_cmp);
                let idx = ((c - 1) as f64 * self.p).round() as usize;
                Some(v[idx])
            }
            _ => Some(self.q[2]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn p2_quantiles_of_a_known_sequence() {
        // 0..10000 shuffled by a fixed stride: the quantiles are known.
        let n = 10_000usize;
        let mut qs = [P2::new(0.05), P2::new(0.5), P2::new(0.95)];
        for i in 0..n {
            let x = ((i * 7919) % n) as f64;
            qs.iter_mut().for_each(|q| q.add(x));
        }
        for (q, want) in qs.iter().zip([500.0, 5000.0, 9500.0]) {
            assert!((q.value().unwrap() - want).abs() < 0.01 * n as f64, "{:?} vs {want}", q.value());
        }
        let mut few = P2::new(0.5);
        [3.0, 1.0, 2.0].iter().for_each(|&x| few.add(x));
        assert_eq!(few.value(), Some(2.0));
    }
}
