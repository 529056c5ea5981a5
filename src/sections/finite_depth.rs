//! The two-dimensional pulsating source in water of finite depth h
//! (docs/theory.md §4.13; John 1950; Wehausen & Laitone 1960 §13), for time
//! dependence e^{+iωt}, as the deep-water source of the same K = ω²/g plus
//! the bottom's image and a smooth remainder:
//!
//! ```text
//! G_h(P, Q) = G_∞(P, Q; K) + ln r_b + D(P, Q),
//! ```
//!
//! r_b the distance from P to the image of Q in the bottom z = −h. With
//! X = y − y_Q, Y = z + z_Q, k₀ tanh k₀h = K, F(k) = e^{−kh}(K + k) /
//! [k (K cosh kh − k sinh kh)] and N₀ = 4π cosh²k₀h / (2k₀h + sinh 2k₀h):
//!
//! ```text
//! Re D = PV∫₀^∞ { 2F(k) cosh k(z+h) cosh k(z_Q+h) cos kX
//!               + e^{kY} [2/(k − K) − 1/k] cos kX − e^{−k}/k } dk
//! Im G_h = N₀ f(z) f(z_Q) cos k₀X,      f(z) = cosh k₀(z+h) / cosh k₀h
//! ```
//!
//! from G_h = ln r + ln r_b + ∫₀^∞ [2F cosh k(z+h) cosh k(z_Q+h) cos kX −
//! 2e^{−k}/k] dk (the bottom condition holds term by term, the free-surface
//! condition K G − G_z = 0 fixes F, the contour passes above the pole k₀
//! for outgoing waves) and ln r = ∫₀^∞ (e^{−k} − e^{−k|z−z_Q|} cos kX)/k dk.
//! The integrand of D is regular at k = 0 (the 1/k terms cancel), and at
//! large k the free-surface images of G_h and G_∞ cancel: it decays like
//! e^{−k(2h − |z − z_Q|)}. D is therefore smooth wherever P and Q are in
//! the fluid; its singularities (the further images) are at least a
//! keel clearance away. Far away G_h → N₀ f(z) f(z_Q) i e^{−ik₀|X|}, the
//! propagating term of John's eigenfunction series, against which the
//! tests check it.
//!
//! **Quadrature.** The poles at K and k₀ are subtracted: with ρ_p the
//! residue of the integrand at p (ρ_K = 2e^{KY} cos KX, ρ_{k₀} =
//! −(N₀/π) f(z) f(z_Q) cos k₀X) and L the larger of the decay's end and
//! k₀ plus two pieces,
//!
//! ```text
//! PV∫₀^∞ g dk = Σ_m w_m g(k_m) + Σ_p ρ_p c_p,
//! c_p = ln(|L − p|/p) − Σ_{k_m < L} w_m/(k_m − p),
//! ```
//!
//! on composite 16-point Gauss–Legendre pieces with breakpoints at 0, K,
//! k₀ (replaced by their midpoint when they nearly coincide) and L: the
//! pieces are at most 14/X_max long (X_max the largest horizontal
//! distance, the cos kX oscillation) and, from k = 0, 2.5/h (the poles of
//! F at ±i k_n, k₁ > π/2h), growing away from 0 as far as the same
//! Bernstein ellipse about i π/2h allows (about 2.5 times their distance
//! from 0: the pole is then relatively farther); they run to
//! 38/(2h − Δ_max) (the decay, Δ_max the largest vertical distance); a
//! piece starting at k is at most k + k₀ long (F's pole at −k₀). When
//! e^{−k₀(2h − Δ_max)} < e^{−45} the poles lie where the integrand is
//! negligible and are not subtracted (the pieces before them keep half
//! their distance from them).
//! Every term is a product of a function of P and one of Q, so the
//! influence of a panel is a sum over the nodes of closed-form panel
//! moments ∫ cosh k(z_Q+h) cos k y_Q ds and ∫ e^{k z_Q} cos k y_Q ds
//! ([`DepthCorrection::influences`]).
//!
//! At ω = ∞ (φ = 0 on z = 0, K → ∞) F → e^{−kh}/(k cosh kh), the
//! bracket 2/(k − K) − 1/k → −1/k, G_∞ = ln r − ln r₂ and there are no
//! poles or imaginary part.

use super::e1::exp_e1;
use super::panel::Panel;
use crate::simd::{exp4_modulus_parts, exp_mean, ln_all};
use crate::water::dispersion;
use faer::Mat;
use num_complex::Complex64;

/// Points per Gauss–Legendre piece of the wave-number integral.
const POINTS_PER_PIECE: usize = 16;

/// The 16-point Gauss–Legendre rule on [0, 1], (node, weight), as
/// [`crate::quadrature::gauss_legendre`] gives it bit for bit (a test
/// checks): every correction uses it, twice per frequency and section.
const PIECE_RULE: [(f64, f64); POINTS_PER_PIECE] = [
    (0.005299532504175031, 0.013576229705877029),
    (0.0277124884633837, 0.031126761969323888),
    (0.06718439880608412, 0.04757925584124645),
    (0.1222977958224985, 0.06231448562776697),
    (0.19106187779867811, 0.07479799440828841),
    (0.2709916111713863, 0.08457825969750128),
    (0.35919822461037054, 0.0913017075224618),
    (0.4524937450811813, 0.09472530522753424),
    (0.5475062549188188, 0.09472530522753424),
    (0.6408017753896295, 0.0913017075224618),
    (0.7290083888286136, 0.08457825969750128),
    (0.8089381222013219, 0.07479799440828841),
    (0.8777022041775016, 0.06231448562776697),
    (0.9328156011939159, 0.04757925584124645),
    (0.9722875115366163, 0.031126761969323888),
    (0.994700467495825, 0.013576229705877029),
];

/// The horizontal and vertical extent the kernel must serve: every
/// |y − y_Q| (with the centreplane mirror, |y + y_Q|) up to
/// `horizontal`, every |z − z_Q| up to `vertical` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// X_max, m.
    pub horizontal: f64,
    /// Δ_max, m (< h).
    pub vertical: f64,
}

impl Reach {
    /// The reach of a set of panels and their centreplane mirrors.
    pub fn of_panels(panels: &[&Panel]) -> Reach {
        let (mut y, mut z) = (0.0_f64, 0.0_f64);
        for p in panels {
            for v in [p.a, p.b] {
                y = y.max(v[0].abs());
                z = z.max(-v[1]);
            }
        }
        Reach {
            horizontal: (2.0 * y).max(1e-9),
            vertical: z,
        }
    }

    /// The reach of the panels of `self` seen also from the point `p`.
    pub fn including(self, p: [f64; 2]) -> Reach {
        let half = 0.5 * self.horizontal;
        Reach {
            horizontal: self.horizontal.max(p[0].abs() + half),
            vertical: self.vertical.max(-p[1]),
        }
    }
}

/// The lengths of the Gauss–Legendre pieces.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pieces {
    /// Growing away from k = 0 as far as the same accuracy allows
    /// ([`grown_piece`]): the solver's.
    Grown,
    /// All of the first piece's length (the reference of the tests).
    #[cfg_attr(not(test), allow(dead_code))]
    Uniform,
}

/// One node of the wave-number quadrature with its three weights.
#[derive(Debug, Clone, Copy)]
struct Node {
    k: f64,
    /// The quadrature weight w.
    weight: f64,
    /// w · 2F(k): the term in cosh k(z+h) cosh k(z_Q+h).
    bottom: f64,
    /// w · [2/(k − K) − 1/k]: the term in e^{k(z + z_Q)}.
    surface: f64,
    /// −w e^{−k}/k: the constant term.
    constant: f64,
    /// e^{−kh}.
    below_depth: f64,
}

/// The finite-depth part ln r_b + D of the source at one frequency and
/// depth, and its propagating wave (module doc).
#[derive(Debug, Clone)]
pub struct DepthCorrection {
    depth: f64,
    /// K = ω²/g; None at ω = ∞.
    k_deep: Option<f64>,
    /// k₀.
    k0: Option<f64>,
    nodes: Vec<Node>,
    /// c_K and c_{k₀} when the poles are subtracted.
    poles: Option<[f64; 2]>,
    /// N₀ (0 at ω = ∞).
    propagating: f64,
    /// The constant term's integral beyond the last node, −E₁(k_end).
    constant_tail: f64,
}

impl DepthCorrection {
    /// The correction at K = `k_deep` (None: ω = ∞) in depth `depth` (m)
    /// for points within `reach` (whose vertical extent must be below h).
    pub fn new(k_deep: Option<f64>, depth: f64, reach: Reach) -> DepthCorrection {
        Self::with_pieces(k_deep, depth, reach, Pieces::Grown)
    }

    /// [`DepthCorrection::new`] on the pieces of `pieces`.
    fn with_pieces(
        k_deep: Option<f64>,
        depth: f64,
        reach: Reach,
        pieces: Pieces,
    ) -> DepthCorrection {
        let h = depth;
        let decay_length = (2.0 * h - reach.vertical).max(h);
        let k_decay = 38.0 / decay_length;
        let piece = (14.0 / reach.horizontal).min(2.5 / h);
        let k0 = k_deep.map(|k| dispersion::depth_wave_number(k * h) / h);
        let subtract = matches!(k0, Some(k0) if k0 * decay_length < 45.0);
        let mut breaks = vec![0.0];
        let mut end = k_decay;
        if let (true, Some(k), Some(k0)) = (subtract, k_deep, k0) {
            // The poles' positions are known to ≈ ε K, so a node a distance
            // d from one errs by ≈ ε K ρ/d: the poles are breakpoints (the
            // nodes then keep 0.5 % of their piece away), or, when closer
            // together than 1e-4 of a piece, their midpoint is.
            if k0 - k < 1e-4 * k.min(piece) {
                breaks.push(0.5 * (k + k0));
            } else {
                breaks.extend([k, k0]);
            }
            // L: past k₀ by two pieces, and at least to the decay's end.
            end = pole_limit(k0, k_decay, piece);
        }
        if end > *breaks.last().unwrap_or(&0.0) {
            breaks.push(end);
        }
        let mut nodes = Vec::new();
        // Pieces grow away from k = 0 (`grown_piece`); F's pole at −k₀
        // limits a piece beginning at k to k + k₀, and unsubtracted poles
        // (beyond the range) the pieces before them (`real_pole_room`).
        let reflected_pole = k0.unwrap_or(f64::INFINITY);
        let ahead = k_deep.filter(|_| !subtract);
        let oscillation = 14.0 / reach.horizontal;
        for pair in breaks.windows(2) {
            let (mut start, b) = (pair[0], pair[1]);
            loop {
                let free = match pieces {
                    Pieces::Grown => {
                        grown_piece(start, oscillation, h).min(real_pole_room(start, ahead, piece))
                    }
                    Pieces::Uniform => piece,
                };
                let mut length = free.min(start + reflected_pole);
                let last = start + 1.5 * length >= b;
                if last {
                    length = b - start;
                }
                for &(x, w) in &PIECE_RULE {
                    nodes.push(node(k_deep, h, start + x * length, w * length));
                }
                if last {
                    break;
                }
                start += length;
            }
        }
        let poles = match (subtract, k_deep, k0) {
            (true, Some(k), Some(k0)) => {
                let limit = pole_limit(k0, k_decay, piece);
                let c = |p: f64| {
                    let sum: f64 = nodes
                        .iter()
                        .filter(|n| n.k < limit)
                        .map(|n| n.weight / (n.k - p))
                        .sum();
                    ((limit - p).abs() / p).ln() - sum
                };
                Some([c(k), c(k0)])
            }
            _ => None,
        };
        let propagating = k0.map_or(0.0, |k0| propagating_factor(k0 * h));
        let constant_tail = -(-end).exp() * exp_e1(Complex64::new(end, 0.0)).re;
        DepthCorrection {
            constant_tail,
            depth,
            k_deep,
            k0,
            nodes,
            poles,
            propagating,
        }
    }

    /// The depth h, m.
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// k₀, the finite-depth wave number (None at ω = ∞).
    pub fn wave_number(&self) -> Option<f64> {
        self.k0
    }

    /// N₀ = 4π cosh²k₀h/(2k₀h + sinh 2k₀h), the propagating wave's
    /// factor (2π in deep water; 0 at ω = ∞).
    pub fn propagating_factor(&self) -> f64 {
        self.propagating
    }

    /// Number of wave-number nodes (the rank of the smooth remainder).
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// f(z) = cosh k₀(z + h)/cosh k₀h and f'(z).
    pub fn depth_factor(&self, z: f64) -> [f64; 2] {
        let Some(k0) = self.k0 else {
            return [0.0, 0.0];
        };
        [
            dispersion::depth_factor(k0, z, self.depth),
            dispersion::depth_factor_slope(k0, z, self.depth),
        ]
    }

    /// Re D and its gradient (∂/∂y, ∂/∂z at P) for one source point
    /// (no mirror), with ln r_b added: Re(G_h − G_∞) at P.
    pub fn real_part(&self, p: [f64; 2], q: [f64; 2]) -> [f64; 3] {
        let h = self.depth;
        let x = p[0] - q[0];
        let (mut v, mut dy, mut dz) = (0.0, 0.0, 0.0);
        for n in &self.nodes {
            let k = n.k;
            let (c, s) = ((k * x).cos(), (k * x).sin());
            let bottom = n.bottom * (k * (q[1] + h)).cosh();
            let surface = n.surface * (k * (p[1] + q[1])).exp();
            let (ch, sh) = ((k * (p[1] + h)).cosh(), (k * (p[1] + h)).sinh());
            v += (bottom * ch + surface) * c + n.constant;
            dy -= k * (bottom * ch + surface) * s;
            dz += k * (bottom * sh + surface) * c;
        }
        if let (Some([c_k, c_0]), Some(k), Some(k0)) = (self.poles, self.k_deep, self.k0) {
            let e = 2.0 * (k * (p[1] + q[1])).exp();
            v += c_k * e * (k * x).cos();
            dy -= c_k * e * k * (k * x).sin();
            dz += c_k * e * k * (k * x).cos();
            let [f, df] = self.depth_factor(p[1]);
            let r = -self.propagating / std::f64::consts::PI * self.depth_factor(q[1])[0];
            v += c_0 * r * f * (k0 * x).cos();
            dy -= c_0 * r * f * k0 * (k0 * x).sin();
            dz += c_0 * r * df * (k0 * x).cos();
        }
        v += self.constant_tail;
        let image = [q[0], -2.0 * h - q[1]];
        let (bx, bz) = (p[0] - image[0], p[1] - image[1]);
        let rb2 = bx * bx + bz * bz;
        [v + 0.5 * rb2.ln(), dy + bx / rb2, dz + bz / rb2]
    }

    /// Im G_h and its gradient at P for one source point:
    /// N₀ f(z) f(z_Q) cos k₀X.
    pub fn imaginary_part(&self, p: [f64; 2], q: [f64; 2]) -> [f64; 3] {
        let Some(k0) = self.k0 else {
            return [0.0; 3];
        };
        let x = p[0] - q[0];
        let [f, df] = self.depth_factor(p[1]);
        let a = self.propagating * self.depth_factor(q[1])[0];
        [
            a * f * (k0 * x).cos(),
            -a * f * k0 * (k0 * x).sin(),
            a * df * (k0 * x).cos(),
        ]
    }

    /// v̂_j = ∫_j f(z_Q) cos(k₀ y_Q) ds of every panel: the columns of the
    /// rank-one imaginary part of the influence matrix, 2N₀ f(z) cos(k₀y)
    /// v̂_j over the panel and its mirror (zero at ω = ∞).
    pub fn wave_moments(&self, sources: &[&Panel]) -> Vec<f64> {
        let Some(k0) = self.k0 else {
            return vec![0.0; sources.len()];
        };
        let tail = 1.0 + (-2.0 * k0 * self.depth).exp();
        sources
            .iter()
            .map(|panel| {
                // f = [e^{k₀z} + e^{−k₀(z+2h)}]/(1 + e^{−2k₀h}), each term ≤ 1.
                let up = exponential_moment(panel, k0, k0, 0.0);
                let below = exponential_moment(panel, -k0, k0, -2.0 * k0 * self.depth);
                (up + below).re / tail
            })
            .collect()
    }

    /// The influence of every source panel and its centreplane mirror,
    /// ∫_{j ∪ j'} (ln r_b + Re D) ds, at every collocation point: its
    /// derivative along the point's direction (one row per point, in
    /// `derivative`) and, for the points that ask for it, its value (one
    /// row per such point, in order, in `value`).
    ///
    /// Per point and node the two exponentials e^{±k(z+h) + iky} (cosh,
    /// sinh, e^{kz} and the trigonometric factors follow) from one complex
    /// exponential and its modulus, four nodes at a time
    /// ([`crate::simd::exp4_modulus_parts`]); per panel vertex and node
    /// e^{kz_Q + iky_Q} and e^{−k(z_Q+h) + iky_Q} likewise (shared by the
    /// panels meeting there); the sum over the nodes is one matrix product.
    ///
    /// The bottom images' logarithms depend on the mesh and the depth
    /// only: `bottom` may give them already computed ([`bottom_images`]).
    pub fn influences(
        &self,
        points: &[CollocationPoint],
        sources: &[&Panel],
        bottom: Option<&Influences>,
    ) -> Influences {
        let h = self.depth;
        let (n_points, n_sources, m) = (points.len(), sources.len(), self.nodes.len());
        let poles = usize::from(self.poles.is_some()) * 2;
        let rank = 2 * m + poles;
        let n_values = points.iter().filter(|p| p.value).count();
        // Field factors (derivative rows, then value rows) × rank, and
        // source moments rank × sources.
        let mut field = Mat::<f64>::zeros(n_points + n_values, rank);
        let moments = self.source_moments(sources, rank);
        let mut value_row = n_points;
        for (r, point) in points.iter().enumerate() {
            let ([y, z], [ny, nz]) = (point.point, point.direction);
            // e^{±k(z+h) + iky} four nodes at a time: cos ky cosh k(z+h) etc.
            // follow, and e^{kz + iky} = e^{k(z+h) + iky} e^{−kh}.
            for (chunk, nodes) in self.nodes.chunks(4).enumerate() {
                let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
                for (l, n) in nodes.iter().enumerate() {
                    a[l] = n.k * (z + h);
                    b[l] = n.k * y;
                }
                let (modulus, up_c, up_s) = exp4_modulus_parts(a, b);
                // e^{−k(z+h) + iky} = e^{k(z+h) + iky}/e^{2k(z+h)}
                // (k(z + h) ≥ 0: 0 where e^{2k(z+h)} overflows).
                let inverse = modulus.map(|m| 1.0 / (m * m));
                let down_c: [f64; 4] = std::array::from_fn(|l| up_c[l] * inverse[l]);
                let down_s: [f64; 4] = std::array::from_fn(|l| up_s[l] * inverse[l]);
                for (l, n) in nodes.iter().enumerate() {
                    let (i, k) = (4 * chunk + l, n.k);
                    let (c_ch, s_ch, c_sh) = (
                        0.5 * (up_c[l] + down_c[l]),
                        0.5 * (up_s[l] + down_s[l]),
                        0.5 * (up_c[l] - down_c[l]),
                    );
                    let (e_c, e_s) = (up_c[l] * n.below_depth, up_s[l] * n.below_depth);
                    field[(r, 2 * i)] = 2.0 * n.bottom * k * (-ny * s_ch + nz * c_sh);
                    field[(r, 2 * i + 1)] = 2.0 * n.surface * k * (-ny * e_s + nz * e_c);
                    if point.value {
                        field[(value_row, 2 * i)] = 2.0 * n.bottom * c_ch;
                        field[(value_row, 2 * i + 1)] = 2.0 * n.surface * e_c;
                    }
                }
            }
            if let (Some([c_k, c_0]), Some(k), Some(k0)) = (self.poles, self.k_deep, self.k0) {
                let (s, c) = (k * y).sin_cos();
                let e = 4.0 * c_k * (k * z).exp();
                field[(r, 2 * m)] = e * k * (-ny * s + nz * c);
                let [f, df] = self.depth_factor(z);
                let (s, c) = (k0 * y).sin_cos();
                let scale = -2.0 * c_0 * self.propagating / std::f64::consts::PI;
                field[(r, 2 * m + 1)] = scale * (-ny * k0 * s * f + nz * c * df);
                if point.value {
                    field[(value_row, 2 * m)] = e * (k * y).cos();
                    field[(value_row, 2 * m + 1)] = scale * c * f;
                }
            }
            if point.value {
                value_row += 1;
            }
        }
        let mut out = Mat::<f64>::zeros(n_points + n_values, n_sources);
        let computed;
        let bottom = match bottom {
            Some(b) => b,
            None => {
                computed = bottom_images(h, points, sources);
                &computed
            }
        };
        let constant: f64 = self.nodes.iter().map(|n| n.constant).sum::<f64>() + self.constant_tail;
        for j in 0..n_sources {
            let length = sources[j].length();
            for r in 0..n_points {
                out[(r, j)] = bottom.derivative[(r, j)];
            }
            for r in 0..n_values {
                out[(n_points + r, j)] = bottom.value[(r, j)] + 2.0 * constant * length;
            }
        }
        faer::linalg::matmul::matmul(
            out.as_mut(),
            faer::Accum::Add,
            field.as_ref(),
            moments.as_ref(),
            1.0,
            faer::Par::Seq,
        );
        Influences {
            derivative: out.subrows(0, n_points).to_owned(),
            value: out.subrows(n_points, n_values).to_owned(),
        }
    }

    /// The source moments, rank × sources: per node ∫ cosh k(z_Q+h)
    /// cos(k y_Q) ds and ∫ e^{k z_Q} cos(k y_Q) ds, then the poles'
    /// ∫ e^{K z_Q} cos(K y_Q) ds and v̂_j. Vertices shared by consecutive
    /// panels are evaluated once.
    fn source_moments(&self, sources: &[&Panel], rank: usize) -> Mat<f64> {
        let h = self.depth;
        let m = self.nodes.len();
        let mut moments = Mat::<f64>::zeros(rank, sources.len());
        let inverse_k: Vec<f64> = self.nodes.iter().map(|n| 1.0 / n.k).collect();
        // e^{kh} and e^{−kh/2} of every node.
        let depth_exponentials: Vec<[f64; 2]> = self
            .nodes
            .iter()
            .map(|n| [(n.k * h).exp(), (-0.5 * n.k * h).exp()])
            .collect();
        // e^{kz + iky} and e^{−k(z+h) + iky} at every vertex and node, four
        // nodes at a time, the second from the first:
        // e^{−k(z+h)} = (e^{−kh/2}/e^{kz})² (each factor finite for
        // −h ≤ z ≤ 0 and kh < 700); consecutive panels share their
        // common vertex.
        let at = |v: [f64; 2]| -> VertexExponentials {
            let mut out = Vec::with_capacity(m);
            for (chunk, nodes) in self.nodes.chunks(4).enumerate() {
                let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
                for (l, n) in nodes.iter().enumerate() {
                    a[l] = n.k * v[1];
                    b[l] = n.k * v[0];
                }
                let (modulus, up_c, up_s) = exp4_modulus_parts(a, b);
                for l in 0..nodes.len() {
                    let t = depth_exponentials[4 * chunk + l][1] / modulus[l];
                    let up = Complex64::new(up_c[l], up_s[l]);
                    out.push((up, up * (t * t)));
                }
            }
            out
        };
        let mut previous: Option<([f64; 2], VertexExponentials)> = None;
        for (j, panel) in sources.iter().enumerate() {
            let start = match previous.take() {
                Some((v, values)) if v == panel.a => values,
                _ => at(panel.a),
            };
            let end = at(panel.b);
            let length = panel.length();
            // The exponents' changes along the panel are k δ and −k δ̄,
            // δ = Δz + iΔy; beyond the series range of exp_mean its
            // difference form L (e₁ − e₀) d̄/|d|² is (e₁ − e₀) δ̄ (L/|δ|²)/k
            // and (e₁ − e₀)(−δ)(L/|δ|²)/k: no division per node.
            let delta = Complex64::new(panel.b[1] - panel.a[1], panel.b[0] - panel.a[0]);
            let delta_sqr = delta.norm_sqr();
            let scale = length / delta_sqr;
            for (i, n) in self.nodes.iter().enumerate() {
                let k = n.k;
                // ∫ e^{kz_Q + iky_Q} ds and ∫ e^{−k(z_Q+h) + iky_Q} ds.
                let (up, below) = if k * k * delta_sqr < 1e-4 {
                    let d_up = k * delta;
                    let d_down = Complex64::new(-d_up.re, d_up.im);
                    (
                        length * exp_mean(d_up, start[i].0, end[i].0),
                        length * exp_mean(d_down, start[i].1, end[i].1),
                    )
                } else {
                    let f = scale * inverse_k[i];
                    (
                        (end[i].0 - start[i].0) * delta.conj() * f,
                        (end[i].1 - start[i].1) * -delta * f,
                    )
                };
                let grow = depth_exponentials[i][0];
                moments[(2 * i, j)] = 0.5 * (grow * up + below).re;
                moments[(2 * i + 1, j)] = up.re;
            }
            previous = Some((panel.b, end));
        }
        // The deep pole's moments ∫ e^{Kz} cos Ky ds: the deep solver's.
        if let (Some(_), Some(k)) = (self.poles, self.k_deep) {
            for (j, v) in super::radiation::wave_moments(k, sources)
                .into_iter()
                .enumerate()
            {
                moments[(2 * m, j)] = v;
            }
        }
        if self.poles.is_some() {
            for (j, v) in self.wave_moments(sources).into_iter().enumerate() {
                moments[(2 * m + 1, j)] = v;
            }
        }
        moments
    }
}

/// The bottom images' logarithms ∫_{j ∪ j'} ln r_b ds in depth `depth`
/// at `points` (derivative rows, value rows as in
/// [`DepthCorrection::influences`]): the reflection of each panel and of
/// its centreplane mirror in z = −h, in closed form (as
/// [`Panel::log_integral`], which the tests compare): per image part of
/// length l, with ξ, η the point's local coordinates, u₀ = −ξ, u₁ = l − ξ
/// and r₀, r₁ its distances from the ends,
/// ∫ ln r ds = ½(u₁ ln r₁² − u₀ ln r₀²) − l + η α, ∇ = ½ ln(r₀²/r₁²) t + α ν,
/// α = atan2(η l, η² + u₀u₁) the subtended angle (the images lie below the
/// bottom, never on the field point). The logarithms of a row four at a
/// time ([`ln_all`]), one atan2 per part. Independent of the frequency.
pub fn bottom_images(depth: f64, points: &[CollocationPoint], sources: &[&Panel]) -> Influences {
    let h = depth;
    let n_values = points.iter().filter(|p| p.value).count();
    // Each image part as (end A, end B): the panel's and its mirror's.
    let parts: Vec<[[f64; 2]; 2]> = sources
        .iter()
        .flat_map(|panel| {
            let reflect = |v: [f64; 2]| [v[0], -2.0 * h - v[1]];
            let mirror = panel.mirrored_in_centreplane();
            [
                [reflect(panel.a), reflect(panel.b)],
                [reflect(mirror.a), reflect(mirror.b)],
            ]
        })
        .collect();
    let geometry: Vec<([f64; 2], f64)> = parts
        .iter()
        .map(|[a, b]| {
            let l = (b[0] - a[0]).hypot(b[1] - a[1]);
            ([(b[0] - a[0]) / l, (b[1] - a[1]) / l], l)
        })
        .collect();
    let mut derivative = Mat::<f64>::zeros(points.len(), sources.len());
    let mut value = Mat::<f64>::zeros(n_values, sources.len());
    let (mut squared, mut logs) = (vec![0.0; 2 * parts.len()], vec![0.0; 2 * parts.len()]);
    let mut value_row = 0;
    for (r, point) in points.iter().enumerate() {
        let ([py, pz], [ny, nz]) = (point.point, point.direction);
        for (pair, [a, b]) in squared.chunks_exact_mut(2).zip(&parts) {
            pair[0] = (py - a[0]).powi(2) + (pz - a[1]).powi(2);
            pair[1] = (py - b[0]).powi(2) + (pz - b[1]).powi(2);
        }
        ln_all(&squared, &mut logs);
        for j in 0..sources.len() {
            let (mut v, mut d) = (0.0, 0.0);
            for part in [2 * j, 2 * j + 1] {
                let (a, (t, l)) = (parts[part][0], geometry[part]);
                let (dy, dz) = (py - a[0], pz - a[1]);
                let xi = dy * t[0] + dz * t[1];
                let eta = dy * t[1] - dz * t[0];
                let (u0, u1) = (-xi, l - xi);
                let (ln0, ln1) = (logs[2 * part], logs[2 * part + 1]);
                let alpha = (eta * l).atan2(eta * eta + u0 * u1);
                v += 0.5 * (u1 * ln1 - u0 * ln0) - l + eta * alpha;
                let d_xi = 0.5 * (ln0 - ln1);
                // ν = (t_z, −t_y).
                d += ny * (d_xi * t[0] + alpha * t[1]) + nz * (d_xi * t[1] - alpha * t[0]);
            }
            derivative[(r, j)] = d;
            if point.value {
                value[(value_row, j)] = v;
            }
        }
        if point.value {
            value_row += 1;
        }
    }
    Influences { derivative, value }
}

/// e^{kz + iky} and e^{−k(z+h) + iky} of one vertex at every node.
type VertexExponentials = Vec<(Complex64, Complex64)>;

/// A point where [`DepthCorrection::influences`] is wanted: the derivative
/// along `direction` and, if `value`, the value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CollocationPoint {
    /// (y, z), m.
    pub point: [f64; 2],
    /// Unit direction of the derivative row.
    pub direction: [f64; 2],
    /// Whether the value row is wanted too.
    pub value: bool,
}

/// The rows of [`DepthCorrection::influences`].
#[derive(Debug, Clone, PartialEq)]
pub struct Influences {
    /// Derivative rows, one per point.
    pub derivative: Mat<f64>,
    /// Value rows, one per point that asked for it.
    pub value: Mat<f64>,
}

/// The ellipse parameter s = (ρ + 1/ρ)/2 of the first piece [0, 2.5/h]
/// about F's nearest complex pole i k₁, k₁ > π/2h (taken at π/2h):
/// 2.5 (s² − 1) = π s. Its Bernstein ellipse ρ = 3.32 bounds the
/// 16-point rule's error by ≈ ρ^{−32} = 2e-17 of the integrand's size.
fn first_piece_ellipse() -> f64 {
    let pi = std::f64::consts::PI;
    (pi + (pi * pi + 25.0).sqrt()) / 5.0
}

/// The length of the piece starting at wave number `start`: the least of
/// `oscillation` (14/X_max, for cos kX) and 2.5/h at k = 0 (as the
/// uniform pieces), and away from k = 0 as long as the same Bernstein
/// ellipse about F's pole i π/2h allows: the ellipse with foci `start`
/// and `start` + L through i d has the sum of the focal distances
/// r₀ + r₁ = s L, so L = 2 (start + s r₀)/(s² − 1), r₀ = |start + i d|,
/// d = π/2h ([`first_piece_ellipse`]): 2.5/h at 0, growing about 2.5
/// times the distance from 0 beyond, never beyond `oscillation`. The
/// integrand is entire elsewhere but for its real poles (subtracted, or
/// see [`real_pole_room`]) and F's pole at −k₀ (the caller's limit).
fn grown_piece(start: f64, oscillation: f64, h: f64) -> f64 {
    let pole_limited = 2.5 / h;
    if oscillation <= pole_limited {
        return oscillation;
    }
    let d = 0.5 * std::f64::consts::PI / h;
    let s = first_piece_ellipse();
    // 2.5/h · (start + s r₀)/(s d): exactly 2.5/h at 0.
    (pole_limited * (start + s * start.hypot(d)) / (s * d)).min(oscillation)
}

/// The room that the real pole `ahead` (K ≈ k₀ past the range, when the
/// poles are not subtracted) leaves a piece starting at `start`: half the
/// distance to it (the piece then stays its own length away, a Bernstein
/// ellipse ρ ≥ 3 + √8, as F's pole at −k₀ leaves), never less than
/// `base` (the uniform pieces' length).
fn real_pole_room(start: f64, ahead: Option<f64>, base: f64) -> f64 {
    ahead.map_or(f64::INFINITY, |p| (0.5 * (p - start)).max(base))
}

/// The end L of the pole-subtracted range: two pieces past k₀ (a piece
/// there being at most 2k₀ long, F's pole at −k₀), and at least to the
/// end of the decay `k_decay`, beyond which the integrand is negligible.
fn pole_limit(k0: f64, k_decay: f64, piece: f64) -> f64 {
    k_decay.max(k0 + 2.0 * piece.min(2.0 * k0))
}

/// 2/(k − K) − 1/k (−1/k at ω = ∞).
fn surface_factor(k_deep: Option<f64>, k: f64) -> f64 {
    match k_deep {
        Some(kd) => 2.0 / (k - kd) - 1.0 / k,
        None => -1.0 / k,
    }
}

/// The node at wave number `k` with quadrature weight `w`.
fn node(k_deep: Option<f64>, h: f64, k: f64, w: f64) -> Node {
    // F = [2e^{−2kh}/(1 + e^{−2kh})] (K + k)/(k (K − k tanh kh)).
    // decay = 1 − tanh kh, so K − k tanh kh = (K − k) + k·decay: no
    // cancellation between K and k tanh kh near the pole k₀ ≈ K.
    let decay = 2.0 * (-2.0 * k * h).exp() / (1.0 + (-2.0 * k * h).exp());
    let ratio = match k_deep {
        Some(kd) => (kd + k) / ((kd - k) + k * decay),
        None => 1.0,
    };
    Node {
        k,
        weight: w,
        bottom: w * 2.0 * decay * ratio / k,
        surface: w * surface_factor(k_deep, k),
        constant: -w * (-k).exp() / k,
        below_depth: (-k * h).exp(),
    }
}

/// N₀ = 4π cosh²x/(2x + sinh 2x) at x = k₀h, without overflow.
fn propagating_factor(x: f64) -> f64 {
    let e = (-2.0 * x).exp();
    // cosh²x = e^{2x}(1 + e^{−2x})²/4, sinh 2x = e^{2x}(1 − e^{−4x})/2.
    4.0 * std::f64::consts::PI * 0.25 * (1.0 + e) * (1.0 + e) / (2.0 * x * e + 0.5 * (1.0 - e * e))
}

/// ∫_panel e^{a z + c + i b y} ds.
fn exponential_moment(panel: &Panel, a: f64, b: f64, c: f64) -> Complex64 {
    let w = |q: [f64; 2]| Complex64::new(a * q[1] + c, b * q[0]);
    let (wa, wb) = (w(panel.a), w(panel.b));
    panel.length() * exp_mean(wb - wa, wa.exp(), wb.exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form of the bottom images equals the panels'
    /// log_integral of each reflected part (value and derivative) to
    /// 1e-12 of max(|value|, 1), a body and lid mesh in depth 4 m.
    #[test]
    fn bottom_images_equal_the_panel_log_integrals() {
        let shape = super::super::geometry::SectionShape::new(vec![
            [0.0, -3.0],
            [4.0, -3.0],
            [5.0, -2.0],
            [5.5, 0.0],
        ]);
        let mesh = shape.mesh(15, 4);
        let sources: Vec<&Panel> = mesh.body.iter().chain(&mesh.lid).collect();
        let nb = mesh.body.len();
        let points: Vec<CollocationPoint> = sources
            .iter()
            .enumerate()
            .map(|(i, p)| CollocationPoint {
                point: p.midpoint(),
                direction: if i < nb { p.normal() } else { [0.0, 1.0] },
                value: i < nb,
            })
            .collect();
        let h = 4.0;
        let fast = bottom_images(h, &points, &sources);
        let mut value_row = 0;
        for (r, point) in points.iter().enumerate() {
            for (j, panel) in sources.iter().enumerate() {
                let reflect = |p: &Panel| Panel {
                    a: [p.a[0], -2.0 * h - p.a[1]],
                    b: [p.b[0], -2.0 * h - p.b[1]],
                };
                let (mut v, mut d) = (0.0, 0.0);
                for image in [reflect(panel), reflect(&panel.mirrored_in_centreplane())] {
                    let log = image.log_integral(point.point, false);
                    v += log.value;
                    d += point.direction[0] * log.d_dy + point.direction[1] * log.d_dz;
                }
                let e = (fast.derivative[(r, j)] - d).abs();
                assert!(e < 1e-12 * d.abs().max(1.0), "{r} {j}: {e:.2e}");
                if point.value {
                    let e = (fast.value[(value_row, j)] - v).abs();
                    assert!(e < 1e-12 * v.abs().max(1.0), "{r} {j}: {e:.2e}");
                }
            }
            if point.value {
                value_row += 1;
            }
        }
    }

    #[test]
    fn piece_rule_is_the_16_point_gauss_legendre_rule() {
        assert_eq!(
            PIECE_RULE.to_vec(),
            crate::quadrature::gauss_legendre(POINTS_PER_PIECE)
        );
    }

    /// The grown pieces give the uniform pieces' kernel (Re of the
    /// correction and its gradient at field and source points over a
    /// 35 m × 10 m section and its centreplane mirror) to 1e-11 of the
    /// larger of |value| and 1 and of |gradient| and 0.1 /m (the deep
    /// source's gradient 1/r at 10 m; the correction's own is often 1e-3),
    /// at h/T 1.05 … 20, K from 1e-3 to 2 /m and ω = ∞, with fewer nodes
    /// (measured: 4.2e-12; 4480 nodes against 8160). Both
    /// meet John's series alike (tests/sections/finite_depth_source.rs).
    #[test]
    fn grown_pieces_give_the_uniform_pieces_kernel() {
        let reach = Reach {
            horizontal: 35.0,
            vertical: 10.0,
        };
        let points = [
            [0.0, -10.0],
            [17.5, -0.3],
            [8.0, -6.0],
            [17.5, 0.0],
            [-17.5, -2.0],
            [1.0, -9.9],
        ];
        let mut worst = 0.0_f64;
        let (mut grown_nodes, mut uniform_nodes) = (0, 0);
        for h in [10.5, 12.0, 15.0, 20.0, 40.0, 200.0] {
            for k in [
                None,
                Some(1e-3),
                Some(0.02),
                Some(0.1),
                Some(0.3),
                Some(0.8),
                Some(2.0),
            ] {
                let grown = DepthCorrection::with_pieces(k, h, reach, Pieces::Grown);
                let uniform = DepthCorrection::with_pieces(k, h, reach, Pieces::Uniform);
                grown_nodes += grown.nodes();
                uniform_nodes += uniform.nodes();
                for p in points {
                    for q in points {
                        let (a, b) = (grown.real_part(p, q), uniform.real_part(p, q));
                        let value = (a[0] - b[0]).abs() / b[0].abs().max(1.0);
                        let gradient =
                            ((a[1] - b[1]).hypot(a[2] - b[2])) / b[1].hypot(b[2]).max(0.1);
                        assert!(
                            value < 1e-11 && gradient < 1e-11,
                            "h {h} K {k:?} P {p:?} Q {q:?}: {value:.2e} {gradient:.2e}"
                        );
                        worst = worst.max(value).max(gradient);
                    }
                }
            }
        }
        eprintln!("grown against uniform pieces: worst {worst:.2e}, nodes {grown_nodes} against {uniform_nodes}");
        assert!(grown_nodes < uniform_nodes);
    }
}
