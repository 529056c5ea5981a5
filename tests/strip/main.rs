//! Tests of the strip-theory stage (`src/strip`).

mod radiation;
mod restoring;
mod support;
