//! What stands between the arm and the controller: a position sensor with white Gaussian noise
//! and encoder quantisation, and actuators with torque limits.

use super::manipulator::Vector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// A seeded, portable noise generator: the same seed gives the same sequence on every platform.
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseSource {
    seed: u64,
    rng: ChaCha8Rng,
}

impl NoiseSource {
    pub fn new(seed: u64) -> Self {
        NoiseSource { seed, rng: ChaCha8Rng::seed_from_u64(seed) }
    }

    /// The generator's position in its stream: with the seed, its whole state.
    pub fn position(&self) -> u128 {
        self.rng.get_word_pos()
    }

    /// The generator of this seed at this stream position.
    pub fn at(seed: u64, position: u128) -> Self {
        let mut source = NoiseSource::new(seed);
        source.rng.set_word_pos(position);
        source
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    fn standard_normal<const N: usize>(&mut self) -> Vector<N> {
        Vector::<N>::from_fn(|_, _| self.rng.sample(StandardNormal))
    }
}

/// Per joint: noise standard deviation and encoder resolution (0 = ideal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionSensor<const N: usize> {
    pub noise_std: Vector<N>,
    pub resolution: Vector<N>,
}

impl<const N: usize> PositionSensor<N> {
    pub fn ideal() -> Self {
        PositionSensor { noise_std: Vector::<N>::zeros(), resolution: Vector::<N>::zeros() }
    }

    /// One reading: the true position plus one noise draw per joint (none for a noise-free
    /// sensor), then rounded to the nearest multiple of the resolution.
    pub fn measure(&self, q: &Vector<N>, noise: &mut NoiseSource) -> Vector<N> {
        let mut reading = *q;
        if self.noise_std.iter().any(|&s| s > 0.0) {
            reading += noise.standard_normal::<N>().component_mul(&self.noise_std);
        }
        for (x, &r) in reading.iter_mut().zip(self.resolution.iter()) {
            let counts = *x / r;
            // Beyond 2^52 counts every f64 is already a whole count: rounding would change
            // nothing but can overflow (a 1e-320 resolution), so the reading stays as it is.
            if r > 0.0 && counts.abs() < 4_503_599_627_370_496.0 {
                *x = counts.round() * r;
            }
        }
        reading
    }
}

/// Clips each joint's torque to [−limit, limit].
pub fn clip<const N: usize>(torque: &Vector<N>, limit: &Vector<N>) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| torque[i].clamp(-limit[i], limit[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ideal_sensor_returns_the_position_bit_for_bit() {
        let q = Vector::<2>::new(0.123456789, -1.0e-17);
        assert_eq!(PositionSensor::ideal().measure(&q, &mut NoiseSource::new(1)), q);
    }

    #[test]
    fn quantised_readings_are_multiples_of_the_resolution() {
        let sensor = PositionSensor { noise_std: Vector::<2>::repeat(1e-3), resolution: Vector::<2>::repeat(0.01) };
        let mut noise = NoiseSource::new(7);
        for k in 0..100 {
            let r = sensor.measure(&Vector::<2>::repeat(k as f64 * 0.0037), &mut noise);
            for x in r.iter() {
                assert!(((x / 0.01) - (x / 0.01).round()).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn a_resolution_below_the_reading_precision_leaves_the_reading_finite() {
        let sensor = PositionSensor { noise_std: Vector::<2>::zeros(), resolution: Vector::<2>::new(1e-320, 5e-324) };
        let q = Vector::<2>::new(0.1, -3.0);
        assert_eq!(sensor.measure(&q, &mut NoiseSource::new(1)), q);
    }

    #[test]
    fn a_restored_generator_continues_the_same_sequence() {
        let sensor = PositionSensor { noise_std: Vector::<2>::repeat(1.0), resolution: Vector::<2>::zeros() };
        let mut a = NoiseSource::new(3);
        sensor.measure(&Vector::<2>::zeros(), &mut a);
        let mut b = NoiseSource::at(a.seed(), a.position());
        assert_eq!(sensor.measure(&Vector::<2>::zeros(), &mut a), sensor.measure(&Vector::<2>::zeros(), &mut b));
    }
}
