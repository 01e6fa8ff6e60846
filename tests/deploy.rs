//! Checks of `deploy/`: the schema validation of `scripts/validate-deploy`,
//! and the wiring between the manifests that no schema sees — a worker that
//! points at a Service name or port that does not exist, a probe on another
//! port than the server's, a Secret key nobody defines, or a state directory
//! that is not on the persistent volume all deploy cleanly and fail later.

use std::path::PathBuf;
use std::process::Command;

use yaml_rust2::{Yaml, YamlLoader};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every YAML document of one file, with the file's path for messages.
fn load(rel: &str) -> Vec<Yaml> {
    let path = root().join(rel);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    YamlLoader::load_from_str(&text).unwrap_or_else(|e| panic!("parsing {}: {e}", path.display()))
}

/// All Kubernetes objects of the kustomization, in its resource order.
fn k8s_objects() -> Vec<Yaml> {
    let kust = load("deploy/k8s/kustomization.yaml").remove(0);
    let resources = kust["resources"]
        .as_vec()
        .expect("deploy/k8s/kustomization.yaml: resources must be a list");
    resources
        .iter()
        .flat_map(|r| {
            let file = r
                .as_str()
                .expect("deploy/k8s/kustomization.yaml: resources entries are file names");
            load(&format!("deploy/k8s/{file}"))
        })
        .filter(|d| !d.is_null())
        .collect()
}

fn find<'a>(objects: &'a [Yaml], kind: &str, name: &str) -> &'a Yaml {
    objects
        .iter()
        .find(|o| o["kind"].as_str() == Some(kind) && o["metadata"]["name"].as_str() == Some(name))
        .unwrap_or_else(|| panic!("deploy/k8s: no {kind} named {name} in the kustomization"))
}

fn list(y: &Yaml) -> &[Yaml] {
    y.as_vec().map(Vec::as_slice).unwrap_or(&[])
}

fn strings(y: &Yaml) -> Vec<String> {
    list(y)
        .iter()
        .map(|v| match v {
            Yaml::String(s) => s.clone(),
            Yaml::Integer(i) => i.to_string(),
            other => panic!("expected a string argument, got {other:?}"),
        })
        .collect()
}

/// The value following `flag` in an argument list.
fn arg_after<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    args.windows(2)
        .find(|w| w[0] == flag)
        .map(|w| w[1].as_str())
}

fn container<'a>(workload: &'a Yaml, name: &str) -> &'a Yaml {
    list(&workload["spec"]["template"]["spec"]["containers"])
        .iter()
        .find(|c| c["name"].as_str() == Some(name))
        .unwrap_or_else(|| {
            panic!(
                "{}: no container named {name}",
                workload["metadata"]["name"].as_str().unwrap_or("?")
            )
        })
}

fn port_of(address: &str) -> i64 {
    address
        .rsplit_once(':')
        .and_then(|(_, p)| p.trim_end_matches('/').parse().ok())
        .unwrap_or_else(|| panic!("{address}: expected HOST:PORT"))
}

/// `http://host:port` → (host, port).
fn host_port(url: &str) -> (String, i64) {
    let rest = url
        .strip_prefix("http://")
        .or_else(|| url.strip_prefix("https://"))
        .unwrap_or_else(|| panic!("{url}: expected an http:// or https:// URL"));
    let (host, _) = rest
        .rsplit_once(':')
        .unwrap_or_else(|| panic!("{url}: the URL must name the port"));
    (host.to_string(), port_of(rest))
}

/// The Service's port named `name`: (port, targetPort as written).
fn service_port(svc: &Yaml, name: &str) -> (i64, Yaml) {
    let p = list(&svc["spec"]["ports"])
        .iter()
        .find(|p| p["name"].as_str() == Some(name))
        .unwrap_or_else(|| panic!("Service greenwave-learner: no port named {name}"));
    (
        p["port"].as_i64().expect("Service port must be a number"),
        p["targetPort"].clone(),
    )
}

/// The container port a Service targetPort (name or number) resolves to.
fn resolve_target(c: &Yaml, target: &Yaml) -> i64 {
    match target {
        Yaml::Integer(n) => *n,
        Yaml::String(name) => list(&c["ports"])
            .iter()
            .find(|p| p["name"].as_str() == Some(name))
            .and_then(|p| p["containerPort"].as_i64())
            .unwrap_or_else(|| panic!("container {:?}: no port named {name}", c["name"])),
        other => panic!("targetPort {other:?}: expected a name or a number"),
    }
}

#[test]
fn validate_deploy_script_passes() {
    let out = Command::new("bash")
        .arg(root().join("scripts/validate-deploy"))
        .current_dir(root())
        .output()
        .expect("running scripts/validate-deploy");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    if out.status.code() == Some(77) && std::env::var("CI").as_deref() != Ok("true") {
        eprintln!("skipping the schema validation of deploy/: {text}");
        return;
    }
    assert!(
        out.status.success(),
        "scripts/validate-deploy failed:\n{text}"
    );
}

#[test]
fn worker_points_at_the_learner_service() {
    let objects = k8s_objects();
    let svc = find(&objects, "Service", "greenwave-learner");
    let sts = find(&objects, "StatefulSet", "greenwave-learner");
    let worker = find(&objects, "Deployment", "greenwave-worker");
    let learner = container(sts, "learner");

    let args = strings(&container(worker, "worker")["args"]);
    assert_eq!(args.first().map(String::as_str), Some("worker"));
    let url = arg_after(&args, "--learner").expect("worker: no --learner");
    let (host, port) = host_port(url);
    let svc_name = svc["metadata"]["name"].as_str().unwrap();
    let ns = svc["metadata"]["namespace"].as_str().unwrap();
    assert!(
        host == svc_name || host.starts_with(&format!("{svc_name}.{ns}.")),
        "worker --learner {url}: host {host} is not the Service {svc_name}"
    );
    let (grpc_port, target) = service_port(svc, "grpc");
    assert_eq!(
        port, grpc_port,
        "worker --learner {url}: port differs from the Service's grpc port"
    );

    // The Service reaches the port the learner listens on, and selects its pods.
    let largs = strings(&learner["args"]);
    let listen = arg_after(&largs, "--listen").expect("learner: no --listen");
    assert_eq!(resolve_target(learner, &target), port_of(listen));
    let labels = sts["spec"]["template"]["metadata"]["labels"]
        .as_hash()
        .expect("learner pod labels");
    for (k, v) in svc["spec"]["selector"].as_hash().expect("Service selector") {
        assert_eq!(
            labels.get(k),
            Some(v),
            "Service selector {k:?} does not match the learner pods"
        );
    }
    assert_eq!(sts["spec"]["serviceName"].as_str(), Some(svc_name));
    assert_eq!(
        sts["spec"]["replicas"].as_i64(),
        Some(1),
        "one learner holds the run"
    );
}

#[test]
fn learner_probes_are_grpc_on_the_service_port() {
    let objects = k8s_objects();
    let svc = find(&objects, "Service", "greenwave-learner");
    let learner = container(
        find(&objects, "StatefulSet", "greenwave-learner"),
        "learner",
    );
    let (grpc_port, target) = service_port(svc, "grpc");
    let container_port = resolve_target(learner, &target);
    for probe in ["startupProbe", "readinessProbe", "livenessProbe"] {
        let p = &learner[probe];
        assert!(!p.is_badvalue(), "learner: no {probe}");
        let port = p["grpc"]["port"]
            .as_i64()
            .unwrap_or_else(|| panic!("learner {probe}: expected a grpc probe with a port"));
        assert_eq!(
            port, container_port,
            "learner {probe}: not on the gRPC port"
        );
        assert_eq!(
            port, grpc_port,
            "learner {probe}: not on the Service's grpc port"
        );
        // The empty service name is the server's overall health.
        assert!(p["grpc"]["service"].is_badvalue() || p["grpc"]["service"].as_str() == Some(""));
    }
}

#[test]
fn metrics_port_matches_the_metrics_listener() {
    let objects = k8s_objects();
    let svc = find(&objects, "Service", "greenwave-learner");
    let learner = container(
        find(&objects, "StatefulSet", "greenwave-learner"),
        "learner",
    );
    let (port, target) = service_port(svc, "metrics");
    let args = strings(&learner["args"]);
    let listen = arg_after(&args, "--metrics-listen").expect("learner: no --metrics-listen");
    assert_eq!(resolve_target(learner, &target), port_of(listen));
    assert_eq!(port, port_of(listen));
    assert_eq!(
        svc["metadata"]["annotations"]["prometheus.io/port"].as_str(),
        Some("9090")
    );
}

#[test]
fn every_token_reference_names_a_key_the_secret_defines() {
    let objects = k8s_objects();
    let secrets: Vec<&Yaml> = objects
        .iter()
        .filter(|o| o["kind"].as_str() == Some("Secret"))
        .collect();
    let mut refs = 0;
    for workload in [
        find(&objects, "StatefulSet", "greenwave-learner"),
        find(&objects, "Deployment", "greenwave-worker"),
    ] {
        let spec = &workload["spec"]["template"]["spec"];
        let all: Vec<&Yaml> = list(&spec["containers"])
            .iter()
            .chain(list(&spec["initContainers"]))
            .collect();
        for c in all {
            let token = list(&c["env"])
                .iter()
                .find(|e| e["name"].as_str() == Some("GREENWAVE_TOKEN"))
                .unwrap_or_else(|| panic!("container {:?}: no GREENWAVE_TOKEN", c["name"]));
            let r = &token["valueFrom"]["secretKeyRef"];
            let (name, key) = (r["name"].as_str().unwrap(), r["key"].as_str().unwrap());
            let secret = secrets
                .iter()
                .find(|s| s["metadata"]["name"].as_str() == Some(name))
                .unwrap_or_else(|| {
                    panic!("container {:?}: Secret {name} is not deployed", c["name"])
                });
            let has = |field: &str| {
                secret[field]
                    .as_hash()
                    .is_some_and(|h| h.contains_key(&Yaml::String(key.to_string())))
            };
            assert!(
                has("stringData") || has("data"),
                "container {:?}: Secret {name} has no key {key}",
                c["name"]
            );
            refs += 1;
        }
    }
    // Learner, worker and both token checks.
    assert_eq!(refs, 4);
}

#[test]
fn the_state_dir_is_on_the_persistent_volume() {
    let objects = k8s_objects();
    let sts = find(&objects, "StatefulSet", "greenwave-learner");
    let learner = container(sts, "learner");
    let args = strings(&learner["args"]);
    let state_dir = arg_after(&args, "--state-dir").expect("learner: no --state-dir");
    let claims: Vec<&str> = list(&sts["spec"]["volumeClaimTemplates"])
        .iter()
        .filter_map(|c| c["metadata"]["name"].as_str())
        .collect();
    let mount = list(&learner["volumeMounts"])
        .iter()
        .find(|m| m["mountPath"].as_str() == Some(state_dir))
        .unwrap_or_else(|| panic!("learner: nothing is mounted at --state-dir {state_dir}"));
    let vol = mount["name"].as_str().unwrap();
    assert!(
        claims.contains(&vol),
        "learner: {state_dir} is mounted from {vol}, not from a volumeClaimTemplate ({claims:?})"
    );
    assert!(
        mount["subPath"].is_badvalue(),
        "a subPath would be created root-owned"
    );
}

#[test]
fn compose_workers_point_at_the_learner_service() {
    let compose = load("deploy/docker-compose.yml").remove(0);
    let services = &compose["services"];
    let worker = strings(&services["worker"]["command"]);
    let learner = strings(&services["learner"]["command"]);
    let (host, port) = host_port(arg_after(&worker, "--learner").expect("worker: no --learner"));
    assert!(
        !services[host.as_str()].is_badvalue(),
        "worker --learner: no service {host}"
    );
    assert_eq!(host, "learner");
    assert_eq!(port, port_of(arg_after(&learner, "--listen").unwrap()));
    let token = "/run/secrets/greenwave_token";
    for (name, cmd) in [("learner", &learner), ("worker", &worker)] {
        assert_eq!(
            arg_after(cmd, "--token-file"),
            Some(token),
            "{name}: --token-file"
        );
    }
    let health = strings(&services["learner"]["healthcheck"]["test"]);
    assert_eq!(arg_after(&health, "--token-file"), Some(token));
}

#[test]
fn the_kustomization_lists_every_manifest() {
    let dir = root().join("deploy/k8s");
    let mut present: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml") && n != "kustomization.yaml")
        .collect();
    present.sort();
    let kust = load("deploy/k8s/kustomization.yaml").remove(0);
    let mut listed = strings(&kust["resources"]);
    listed.sort();
    assert_eq!(listed, present, "deploy/k8s/kustomization.yaml: resources");
}
