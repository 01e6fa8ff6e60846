//! Rebuilds greenwave-common (its `catalog`) when a built-in scenario changes: the
//! scenarios are embedded with `include_dir!`, which cargo does not track.

fn main() {
    println!("cargo:rerun-if-changed=../scenarios/network-a");
    println!("cargo:rerun-if-changed=../scenarios/network-b");
    println!("cargo:rerun-if-changed=build.rs");
}
