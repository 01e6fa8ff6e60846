//! The learner side of greenwave.
