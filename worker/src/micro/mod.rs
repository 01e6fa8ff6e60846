//! `micro`: greenwave's built-in microscopic traffic engine.
