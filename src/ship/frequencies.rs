//! Frequency grids (rad/s), checked: finite, 0 < min < max, 2 ≤ count.

use crate::error::FieldError;

/// Equally spaced frequencies from `min` to `max` inclusive.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid {
    values: Vec<f64>,
}

impl FrequencyGrid {
    /// A grid of `count` frequencies from `min` to `max`, rad/s; `fields`
    /// names the three inputs in error messages.
    pub fn new(
        min: f64,
        max: f64,
        count: usize,
        fields: [&str; 3],
    ) -> Result<FrequencyGrid, FieldError> {
        if !(min.is_finite() && min > 0.0) {
            return Err(FieldError::new(
                fields[0],
                min,
                "a positive finite frequency in rad/s",
            ));
        }
        if !(max.is_finite() && max > min) {
            return Err(FieldError::new(
                fields[1],
                max,
                format!("a finite frequency above {} = {min} rad/s", fields[0]),
            ));
        }
        if !(2..=100_000).contains(&count) {
            return Err(FieldError::new(
                fields[2],
                count,
                "a count from 2 to 100000",
            ));
        }
        Ok(FrequencyGrid {
            values: (0..count)
                .map(|i| min + (max - min) * i as f64 / (count - 1) as f64)
                .collect(),
        })
    }

    /// The frequencies.
    pub fn values(&self) -> &[f64] {
        &self.values
    }
}
