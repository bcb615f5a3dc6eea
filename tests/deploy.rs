//! `deploy/` checked without a cluster or a Docker engine (issue 13 item 6): the
//! Kubernetes manifests, the compose file and nginx's configuration are parsed and
//! held against each other, against the Dockerfile's image and against what the
//! binary accepts (`gripmap serve --help`). `tests/replicas/run.sh` runs the real
//! thing: two replicas behind nginx on one PostgreSQL.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::process::Command;

use serde::Deserialize;
use yaml_serde::Value;

// ---------------------------------------------------------------------------
// Reading the files

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(repo().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Every YAML document of a file, merge keys (`<<: *anchor`) applied.
fn yaml_documents(path: &str) -> Vec<Value> {
    let text = read(path);
    yaml_serde::Deserializer::from_str(&text)
        .map(|document| {
            let mut value = Value::deserialize(document).unwrap_or_else(|e| panic!("{path}: {e}"));
            value
                .apply_merge()
                .unwrap_or_else(|e| panic!("{path}: {e}"));
            value
        })
        .filter(|v| !v.is_null())
        .collect()
}

/// The Kubernetes objects of `deploy/kubernetes/` (every `.yaml` but the
/// kustomization), with the file each is in.
fn manifests() -> Vec<(String, Value)> {
    let dir = repo().join("deploy/kubernetes");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").file_name())
        .map(|name| name.to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".yaml") && name != "kustomization.yaml")
        .collect();
    files.sort();
    files
        .into_iter()
        .flat_map(|file| {
            yaml_documents(&format!("deploy/kubernetes/{file}"))
                .into_iter()
                .map(move |doc| (file.clone(), doc))
        })
        .collect()
}

/// The one object of `kind`.
fn object(kind: &str) -> Value {
    let mut found: Vec<Value> = manifests()
        .into_iter()
        .filter(|(_, doc)| doc.get("kind").and_then(Value::as_str) == Some(kind))
        .map(|(_, doc)| doc)
        .collect();
    assert_eq!(found.len(), 1, "deploy/kubernetes/ has one {kind}");
    found.remove(0)
}

/// The value at a dotted path (`spec.template.spec`; a number indexes a sequence).
fn at<'a>(value: &'a Value, path: &str) -> &'a Value {
    let mut here = value;
    for part in path.split('.') {
        let next = match part.parse::<usize>() {
            Ok(i) => here.get(i),
            Err(_) => here.get(part),
        };
        here = next.unwrap_or_else(|| panic!("no `{part}` in `{path}` of {value:?}"));
    }
    here
}

fn text<'a>(value: &'a Value, path: &str) -> &'a str {
    at(value, path)
        .as_str()
        .unwrap_or_else(|| panic!("`{path}` is not a string: {:?}", at(value, path)))
}

fn number(value: &Value, path: &str) -> u64 {
    at(value, path)
        .as_u64()
        .unwrap_or_else(|| panic!("`{path}` is not a whole number: {:?}", at(value, path)))
}

fn sequence<'a>(value: &'a Value, path: &str) -> &'a Vec<Value> {
    at(value, path)
        .as_sequence()
        .unwrap_or_else(|| panic!("`{path}` is not a list"))
}

fn strings(value: &Value, path: &str) -> Vec<String> {
    sequence(value, path)
        .iter()
        .map(|v| v.as_str().expect("a string").to_owned())
        .collect()
}

/// A label map as pairs.
fn labels(value: &Value, path: &str) -> BTreeMap<String, String> {
    at(value, path)
        .as_mapping()
        .unwrap_or_else(|| panic!("`{path}` is not a map"))
        .iter()
        .map(|(k, v)| {
            let k = k.as_str().expect("a label name").to_owned();
            (k, v.as_str().expect("a label value").to_owned())
        })
        .collect()
}

/// The port of an address `host:port`.
fn port_of(address: &str) -> u16 {
    let (_, port) = address
        .rsplit_once(':')
        .unwrap_or_else(|| panic!("`{address}` has no port"));
    port.parse()
        .unwrap_or_else(|_| panic!("`{address}`: bad port"))
}

// ---------------------------------------------------------------------------
// What the image and the binary are

/// The run stage of the Dockerfile.
#[derive(Debug)]
struct Image {
    user: u64,
    exposed: u16,
    env: BTreeMap<String, String>,
    entrypoint: Vec<String>,
}

fn image() -> Image {
    let text = read("Dockerfile");
    let stage = text.rsplit("\nFROM ").next().expect("a FROM");
    let mut image = Image {
        user: 0,
        exposed: 0,
        env: BTreeMap::new(),
        entrypoint: Vec::new(),
    };
    for line in stage.lines() {
        let (word, rest) = line.split_once(' ').unwrap_or((line, ""));
        match word {
            "USER" => image.user = rest.trim().parse().expect("a numeric USER"),
            "EXPOSE" => image.exposed = rest.trim().parse().expect("one EXPOSEd port"),
            "ENV" => {
                let (name, value) = rest.trim().split_once('=').expect("ENV NAME=value");
                image.env.insert(name.to_owned(), value.to_owned());
            }
            "ENTRYPOINT" => {
                image.entrypoint = serde_json::from_str(rest).expect("ENTRYPOINT as JSON")
            }
            _ => {}
        }
    }
    image
}

/// What `gripmap serve` accepts, read from its `--help`.
#[derive(Debug)]
struct Accepted {
    flags: BTreeSet<String>,
    env: BTreeSet<String>,
    commands: BTreeSet<String>,
}

fn accepted() -> Accepted {
    let help = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_gripmap"))
            .args(args)
            .env_clear()
            .output()
            .expect("gripmap runs");
        assert!(out.status.success(), "gripmap {args:?} failed");
        String::from_utf8(out.stdout).expect("UTF-8 help")
    };
    let serve = help(&["serve", "--help"]);
    let mut accepted = Accepted {
        flags: BTreeSet::new(),
        env: BTreeSet::new(),
        commands: BTreeSet::new(),
    };
    for line in serve.lines().map(str::trim) {
        for word in line.split([' ', ',']) {
            if word.starts_with("--") {
                accepted.flags.insert(word.to_owned());
            }
        }
        if let Some((_, env)) = line.split_once("[env: ") {
            let name = env.split(['=', ']']).next().expect("an env name");
            accepted.env.insert(name.to_owned());
        }
    }
    let top = help(&["--help"]);
    let commands = top
        .split("Commands:")
        .nth(1)
        .and_then(|rest| rest.split("Options:").next())
        .expect("a Commands: section");
    for line in commands.lines() {
        if let Some(word) = line.split_whitespace().next() {
            accepted.commands.insert(word.to_owned());
        }
    }
    // Sanity: the help was read (a change of clap's layout fails here, not later).
    for flag in ["--addr", "--database-url", "--trust-proxy"] {
        assert!(accepted.flags.contains(flag), "{flag} in {accepted:?}");
    }
    for env in ["GRIPMAP_DATABASE_URL", "GRIPMAP_BOOTSTRAP_ADMIN_TOKEN"] {
        assert!(accepted.env.contains(env), "{env} in {accepted:?}");
    }
    assert!(accepted.commands.contains("serve"), "{accepted:?}");
    accepted
}

/// Environment variables the binary reads besides its options' (`tracing`'s filter).
const OTHER_ENV: [&str; 1] = ["RUST_LOG"];

/// Fails unless `args` are a subcommand and options the binary accepts.
fn check_args(accepted: &Accepted, args: &[String], what: &str) {
    let (command, options) = args
        .split_first()
        .unwrap_or_else(|| panic!("{what}: no args"));
    assert!(
        accepted.commands.contains(command),
        "{what}: `{command}` is not a gripmap command ({:?})",
        accepted.commands
    );
    for option in options.iter().filter(|a| a.starts_with('-')) {
        let flag = option.split('=').next().expect("split gives one part");
        assert!(
            accepted.flags.contains(flag),
            "{what}: gripmap serve does not accept {flag}"
        );
    }
}

fn check_env_name(accepted: &Accepted, name: &str, what: &str) {
    assert!(
        accepted.env.contains(name) || OTHER_ENV.contains(&name),
        "{what}: gripmap reads no {name} (it reads {:?})",
        accepted.env
    );
}

// ---------------------------------------------------------------------------
// Kubernetes

/// The Deployment's container (its only one).
fn container(deployment: &Value) -> &Value {
    let containers = sequence(deployment, "spec.template.spec.containers");
    assert_eq!(containers.len(), 1, "one container");
    &containers[0]
}

/// A container port given by number or by name.
fn resolve_port(container: &Value, port: &Value) -> u64 {
    if let Some(n) = port.as_u64() {
        return n;
    }
    let name = port.as_str().expect("a port number or name");
    sequence(container, "ports")
        .iter()
        .find(|p| p.get("name").and_then(Value::as_str) == Some(name))
        .map(|p| number(p, "containerPort"))
        .unwrap_or_else(|| panic!("the container has no port named {name}"))
}

/// The container's environment as name → the entry.
fn container_env(container: &Value) -> BTreeMap<String, Value> {
    sequence(container, "env")
        .iter()
        .map(|e| (text(e, "name").to_owned(), e.clone()))
        .collect()
}

/// Every `secretKeyRef` anywhere below `value`.
fn secret_key_refs(value: &Value, found: &mut Vec<(String, String)>) {
    match value {
        Value::Mapping(map) => {
            for (key, child) in map {
                if key.as_str() == Some("secretKeyRef") {
                    found.push((
                        text(child, "name").to_owned(),
                        text(child, "key").to_owned(),
                    ));
                } else {
                    secret_key_refs(child, found);
                }
            }
        }
        Value::Sequence(items) => items.iter().for_each(|v| secret_key_refs(v, found)),
        _ => {}
    }
}

#[test]
fn kubernetes_has_each_kind_once_and_kustomize_applies_all_but_the_secret_example() {
    let kinds: Vec<(String, String)> = manifests()
        .iter()
        .map(|(file, doc)| (text(doc, "kind").to_owned(), file.clone()))
        .collect();
    for kind in [
        "Deployment",
        "Service",
        "HorizontalPodAutoscaler",
        "PodDisruptionBudget",
        "Secret",
    ] {
        let n = kinds.iter().filter(|(k, _)| k == kind).count();
        assert_eq!(n, 1, "one {kind} in deploy/kubernetes/ ({kinds:?})");
    }
    let kustomization = &yaml_documents("deploy/kubernetes/kustomization.yaml")[0];
    let listed: BTreeSet<String> = strings(kustomization, "resources").into_iter().collect();
    let expected: BTreeSet<String> = kinds
        .iter()
        .filter(|(kind, _)| kind != "Secret")
        .map(|(_, file)| file.clone())
        .collect();
    assert_eq!(
        listed, expected,
        "kustomization.yaml lists every manifest but the Secret example"
    );
}

#[test]
fn probes_hit_healthz_on_the_port_the_service_targets_and_the_binary_listens_on() {
    let deployment = object("Deployment");
    let service = object("Service");
    let container = container(&deployment);
    let image = image();

    // The port the binary listens on: the container's GRIPMAP_ADDR, else the image's.
    let env = container_env(container);
    let addr = env
        .get("GRIPMAP_ADDR")
        .map(|e| text(e, "value").to_owned())
        .or_else(|| image.env.get("GRIPMAP_ADDR").cloned())
        .expect("GRIPMAP_ADDR in the container or the image");
    assert!(
        addr.starts_with("0.0.0.0:") || addr.starts_with("[::]:"),
        "the pod listens on every address, not {addr}"
    );
    let listening = u64::from(port_of(&addr));
    assert_eq!(
        listening,
        u64::from(image.exposed),
        "the image EXPOSEs that port"
    );

    let ports = sequence(&service, "spec.ports");
    assert_eq!(ports.len(), 1);
    let target = resolve_port(container, at(&ports[0], "targetPort"));
    assert_eq!(
        target, listening,
        "the Service targets the port gripmap listens on"
    );

    for probe in ["readinessProbe", "livenessProbe"] {
        let get = at(container, &format!("{probe}.httpGet"));
        assert_eq!(text(get, "path"), "/healthz", "{probe}");
        assert_eq!(
            resolve_port(container, at(get, "port")),
            target,
            "{probe} port"
        );
    }
}

#[test]
fn the_service_the_deployment_and_the_budget_select_the_pods() {
    let deployment = object("Deployment");
    let pods = labels(&deployment, "spec.template.metadata.labels");
    for (what, selector) in [
        (
            "Deployment",
            labels(&deployment, "spec.selector.matchLabels"),
        ),
        ("Service", labels(&object("Service"), "spec.selector")),
        (
            "PodDisruptionBudget",
            labels(&object("PodDisruptionBudget"), "spec.selector.matchLabels"),
        ),
    ] {
        assert!(!selector.is_empty(), "{what}'s selector is empty");
        for (k, v) in &selector {
            assert_eq!(
                pods.get(k),
                Some(v),
                "{what} selects {k}={v}; the pods have {pods:?}"
            );
        }
    }
}

#[test]
fn the_autoscaler_scales_the_deployment_on_the_cpu_it_requests() {
    let deployment = object("Deployment");
    let hpa = object("HorizontalPodAutoscaler");
    assert_eq!(text(&hpa, "apiVersion"), "autoscaling/v2");
    let target = at(&hpa, "spec.scaleTargetRef");
    assert_eq!(text(target, "kind"), "Deployment");
    assert_eq!(text(target, "apiVersion"), text(&deployment, "apiVersion"));
    assert_eq!(text(target, "name"), text(&deployment, "metadata.name"));

    let min = number(&hpa, "spec.minReplicas");
    assert!(min >= 2, "at least two replicas");
    assert!(number(&hpa, "spec.maxReplicas") > min);
    assert!(number(&deployment, "spec.replicas") >= 2);

    let metrics = sequence(&hpa, "spec.metrics");
    let cpu = metrics
        .iter()
        .find(|m| {
            m.get("resource")
                .and_then(|r| r.get("name"))
                .and_then(Value::as_str)
                == Some("cpu")
        })
        .expect("a CPU metric");
    assert_eq!(text(cpu, "resource.target.type"), "Utilization");
    let utilisation = number(cpu, "resource.target.averageUtilization");
    assert!((1..=100).contains(&utilisation));
    // Utilisation is relative to the request: without one the HPA cannot scale.
    let container = container(&deployment);
    for kind in ["requests", "limits"] {
        for resource in ["cpu", "memory"] {
            at(container, &format!("resources.{kind}.{resource}"));
        }
    }
    // One compute thread per CPU of the limit: more would be throttled, fewer idle.
    let threads = container_env(container)["GRIPMAP_THREADS"].clone();
    assert_eq!(
        text(&threads, "value"),
        text(container, "resources.limits.cpu"),
        "GRIPMAP_THREADS is the CPU limit"
    );
}

#[test]
fn every_secret_reference_is_a_key_of_the_example_secret_and_the_example_is_a_placeholder() {
    let deployment = object("Deployment");
    let secret = object("Secret");
    let name = text(&secret, "metadata.name");
    let data = at(&secret, "stringData").as_mapping().expect("stringData");
    let keys: BTreeSet<&str> = data.keys().map(|k| k.as_str().expect("a key")).collect();

    let mut refs = Vec::new();
    secret_key_refs(&deployment, &mut refs);
    for (secret_name, key) in &refs {
        assert_eq!(
            secret_name, name,
            "the Deployment reads the Secret {secret_name}"
        );
        assert!(
            keys.contains(key.as_str()),
            "the Secret example has no key {key} ({keys:?})"
        );
    }
    let used: BTreeSet<&str> = refs.iter().map(|(_, k)| k.as_str()).collect();
    assert_eq!(used, keys, "every key of the example is read");

    // The credentials come from the Secret, never from a literal value.
    let env = container_env(container(&deployment));
    for var in ["GRIPMAP_DATABASE_URL", "GRIPMAP_BOOTSTRAP_ADMIN_TOKEN"] {
        let entry = env.get(var).unwrap_or_else(|| panic!("{var} is set"));
        assert!(entry.get("value").is_none(), "{var} is a literal");
        at(entry, "valueFrom.secretKeyRef");
    }

    // Placeholders only, and a bootstrap token gripmap refuses (under 32 characters),
    // so the example applied by mistake starts nothing with a published token.
    for (key, value) in data {
        let value = value.as_str().expect("a string value");
        assert!(
            value.contains("CHANGE-ME"),
            "{key:?} is not a placeholder: {value}"
        );
    }
    let bootstrap = env["GRIPMAP_BOOTSTRAP_ADMIN_TOKEN"].clone();
    let key = text(&bootstrap, "valueFrom.secretKeyRef.key");
    let placeholder = text(&secret, &format!("stringData.{key}"));
    assert!(
        placeholder.chars().count() < 32,
        "gripmap would accept {placeholder}"
    );
}

#[test]
fn the_deployment_runs_the_image_s_binary_as_its_user_with_options_it_accepts() {
    let accepted = accepted();
    let image = image();
    let deployment = object("Deployment");
    let pod = at(&deployment, "spec.template.spec");
    let container = container(&deployment);

    assert!(
        image
            .entrypoint
            .first()
            .is_some_and(|e| e.ends_with("/gripmap")),
        "the image's entrypoint is the binary: {:?}",
        image.entrypoint
    );
    assert!(
        container.get("command").is_none(),
        "`command` would replace the entrypoint"
    );
    check_args(
        &accepted,
        &strings(container, "args"),
        "the Deployment's args",
    );
    for name in container_env(container).keys() {
        check_env_name(&accepted, name, "the Deployment");
    }

    assert_eq!(
        at(pod, "securityContext.runAsNonRoot").as_bool(),
        Some(true)
    );
    assert_eq!(
        number(pod, "securityContext.runAsUser"),
        image.user,
        "the image's USER"
    );
    assert_eq!(
        at(container, "securityContext.allowPrivilegeEscalation").as_bool(),
        Some(false)
    );

    // The drain of SIGTERM ends before the kubelet's SIGKILL.
    let grace_ms = container_env(container)
        .get("GRIPMAP_SHUTDOWN_GRACE_MS")
        .map_or(30_000, |e| text(e, "value").parse().expect("a number"));
    assert!(number(pod, "terminationGracePeriodSeconds") * 1000 > grace_ms);
}

// ---------------------------------------------------------------------------
// docker compose and nginx

fn compose() -> Value {
    let mut docs = yaml_documents("deploy/docker-compose.yml");
    assert_eq!(docs.len(), 1);
    docs.remove(0)
}

/// The services built from the repository's Dockerfile, by name.
fn replicas(compose: &Value) -> BTreeMap<String, Value> {
    at(compose, "services")
        .as_mapping()
        .expect("services")
        .iter()
        .filter(|(_, s)| s.get("build").is_some())
        .map(|(name, s)| (name.as_str().expect("a name").to_owned(), s.clone()))
        .collect()
}

/// The `${NAME…}` variables a text interpolates.
fn variables(text: &str) -> BTreeSet<String> {
    text.split("${")
        .skip(1)
        .map(|rest| {
            rest.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .next()
                .expect("split gives one part")
                .to_owned()
        })
        .collect()
}

#[test]
fn compose_runs_two_replicas_of_the_dockerfile_on_a_healthy_postgres_behind_nginx() {
    let accepted = accepted();
    let compose = compose();
    let services = at(&compose, "services");
    let replicas = replicas(&compose);
    assert_eq!(
        replicas.len(),
        2,
        "two gripmap replicas: {:?}",
        replicas.keys()
    );

    let postgres = at(services, "postgres");
    assert!(text(postgres, "image").starts_with("postgres:"));
    assert!(
        !sequence(postgres, "healthcheck.test").is_empty(),
        "postgres has a healthcheck"
    );

    for (name, replica) in &replicas {
        assert_eq!(text(replica, "build.dockerfile"), "Dockerfile", "{name}");
        let context = repo().join("deploy").join(text(replica, "build.context"));
        assert!(
            context.join("Dockerfile").is_file(),
            "{name}: the build context has the Dockerfile"
        );
        assert_eq!(
            text(replica, "depends_on.postgres.condition"),
            "service_healthy",
            "{name} waits for a healthy postgres"
        );
        check_args(&accepted, &strings(replica, "command"), name);
        let env = at(replica, "environment").as_mapping().expect("a map");
        for key in env.keys() {
            check_env_name(&accepted, key.as_str().expect("a name"), name);
        }
        let url = text(replica, "environment.GRIPMAP_DATABASE_URL");
        let host = url
            .rsplit_once('@')
            .and_then(|(_, rest)| rest.split([':', '/']).next())
            .expect("a host in the database URL");
        assert_eq!(host, "postgres", "{name} reaches the postgres service");
        let token = text(replica, "environment.GRIPMAP_BOOTSTRAP_ADMIN_TOKEN");
        assert!(
            token.starts_with("${"),
            "{name}: the token is not written in the file"
        );
    }

    // Every variable the file interpolates is in the env file example, as a
    // placeholder.
    let example = read("deploy/env.example");
    let defined: BTreeMap<&str, &str> = example
        .lines()
        .filter(|l| !l.starts_with('#') && l.contains('='))
        .map(|l| l.split_once('=').expect("NAME=value"))
        .collect();
    let used = variables(&read("deploy/docker-compose.yml"));
    assert!(!used.is_empty());
    for var in &used {
        let value = defined
            .get(var.as_str())
            .unwrap_or_else(|| panic!("env.example has no {var}"));
        assert!(
            value.contains("CHANGE-ME"),
            "env.example's {var} is not a placeholder"
        );
    }

    let nginx = at(services, "nginx");
    assert!(
        strings(nginx, "volumes")
            .iter()
            .any(|v| v.starts_with("./nginx.conf:/etc/nginx/conf.d/"))
    );
    for name in replicas.keys() {
        assert_eq!(
            text(nginx, &format!("depends_on.{name}.condition")),
            "service_healthy"
        );
    }
}

/// An nginx directive: its name, arguments and block.
#[derive(Debug)]
struct Directive {
    name: String,
    args: Vec<String>,
    block: Vec<Directive>,
}

/// nginx's configuration syntax: words, quoted strings, `;`, `{ … }`, `#` comments.
fn nginx_tokens(text: &str) -> Vec<String> {
    let mut tokens = Vec::new();
    for line in text.lines() {
        let mut chars = line.chars().peekable();
        while let Some(&c) = chars.peek() {
            match c {
                '#' => break,
                c if c.is_whitespace() => {
                    chars.next();
                }
                ';' | '{' | '}' => {
                    tokens.push(c.to_string());
                    chars.next();
                }
                '"' => {
                    chars.next();
                    let word: String = chars.by_ref().take_while(|&c| c != '"').collect();
                    tokens.push(word);
                }
                _ => {
                    let mut word = String::new();
                    while let Some(&c) = chars.peek() {
                        if c.is_whitespace() || matches!(c, ';' | '{' | '}') {
                            break;
                        }
                        word.push(c);
                        chars.next();
                    }
                    tokens.push(word);
                }
            }
        }
    }
    tokens
}

fn nginx_block(tokens: &mut std::iter::Peekable<std::vec::IntoIter<String>>) -> Vec<Directive> {
    let mut block = Vec::new();
    while let Some(name) = tokens.next() {
        if name == "}" {
            return block;
        }
        let mut args = Vec::new();
        loop {
            let token = tokens
                .next()
                .unwrap_or_else(|| panic!("nginx.conf: `{name}` is not ended"));
            match token.as_str() {
                ";" => {
                    block.push(Directive {
                        name,
                        args,
                        block: Vec::new(),
                    });
                    break;
                }
                "{" => {
                    let inner = nginx_block(tokens);
                    block.push(Directive {
                        name,
                        args,
                        block: inner,
                    });
                    break;
                }
                _ => args.push(token),
            }
        }
    }
    block
}

fn nginx_conf() -> Vec<Directive> {
    let mut tokens = nginx_tokens(&read("deploy/nginx.conf"))
        .into_iter()
        .peekable();
    nginx_block(&mut tokens)
}

fn directives<'a>(block: &'a [Directive], name: &str) -> Vec<&'a Directive> {
    block.iter().filter(|d| d.name == name).collect()
}

#[test]
fn nginx_balances_the_compose_replicas_and_sets_the_client_address() {
    let compose = compose();
    let replicas = replicas(&compose);
    let conf = nginx_conf();

    let upstreams = directives(&conf, "upstream");
    assert_eq!(upstreams.len(), 1);
    let upstream = upstreams[0];
    let servers: BTreeSet<String> = directives(&upstream.block, "server")
        .iter()
        .map(|d| d.args[0].clone())
        .collect();
    let expected: BTreeSet<String> = replicas
        .iter()
        .map(|(name, r)| {
            let port = port_of(text(r, "environment.GRIPMAP_ADDR"));
            format!("{name}:{port}")
        })
        .collect();
    assert_eq!(
        servers, expected,
        "the upstream is the compose replicas on their port"
    );

    let servers = directives(&conf, "server");
    assert_eq!(servers.len(), 1);
    let server = servers[0];
    let listen = &directives(&server.block, "listen")[0].args[0];
    let published = strings(at(&compose, "services.nginx"), "ports");
    assert!(
        published.iter().any(|p| p.ends_with(&format!(":{listen}"))),
        "compose publishes nginx's port {listen}: {published:?}"
    );

    let location = directives(&server.block, "location")
        .into_iter()
        .find(|l| l.args == ["/"])
        .expect("location /");
    let proxy_pass = &directives(&location.block, "proxy_pass")[0].args;
    assert_eq!(proxy_pass, &[format!("http://{}", upstream.args[0])]);

    // With --trust-proxy the replicas believe X-Forwarded-For's last address (the
    // proxy's peer); nginx sets it to the peer, so no address a client wrote is there.
    let uses_trust_proxy = replicas
        .values()
        .all(|r| strings(r, "command").iter().any(|a| a == "--trust-proxy"));
    assert!(uses_trust_proxy);
    let forwarded: Vec<&Vec<String>> = directives(&location.block, "proxy_set_header")
        .into_iter()
        .map(|d| &d.args)
        .filter(|args| args[0].eq_ignore_ascii_case("X-Forwarded-For"))
        .collect();
    assert_eq!(
        forwarded,
        [&vec![
            "X-Forwarded-For".to_owned(),
            "$remote_addr".to_owned()
        ]]
    );

    // A POST (a compute request, a tags change) is never replayed on the other
    // replica; the conditional PUT and DELETE may be (see nginx.conf).
    for next in directives(&location.block, "proxy_next_upstream") {
        assert!(!next.args.iter().any(|a| a == "non_idempotent"), "{next:?}");
    }
}

#[test]
fn the_nginx_reader_reads_blocks_quotes_and_comments() {
    let mut tokens = nginx_tokens("a 1; # x { ;\nb \"c d\" { e; }\n")
        .into_iter()
        .peekable();
    let conf = nginx_block(&mut tokens);
    assert_eq!(conf.len(), 2);
    assert_eq!(
        (conf[0].name.as_str(), conf[0].args.as_slice()),
        ("a", &["1".to_owned()][..])
    );
    assert_eq!(conf[1].args, ["c d"]);
    assert_eq!(conf[1].block[0].name, "e");
}
