// Generates the tonic/prost code for greenwave.proto with a vendored protoc,
// so that a plain `cargo build` needs nothing installed.
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let protoc = protoc_bin_vendored::protoc_bin_path()?;
    std::env::set_var("PROTOC", protoc);
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR")?);
    tonic_prost_build::configure()
        .file_descriptor_set_path(out.join("greenwave_descriptor.bin"))
        .compile_protos(&["greenwave.proto"], &["."])?;
    println!("cargo:rerun-if-changed=greenwave.proto");
    Ok(())
}
