//! The set-up library's store, the same checks on SQLite (always, in a temporary
//! directory) and on PostgreSQL (when `GRIPMAP_TEST_DATABASE_URL` names a server;
//! each test then creates its own database on it). CI sets that variable and
//! `GRIPMAP_REQUIRE_POSTGRES=1`, which turns a missing server into a failure.

use std::collections::BTreeSet;
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::Arc;

use gripmap::library::{ETag, Library, LibraryError, ListQuery, Location, NewVersion, SetupName};
use sqlx::Row;

/// A library in a fresh temporary directory (kept alive with the library).
async fn sqlite() -> (Library, tempfile::TempDir) {
    let dir = tempfile::tempdir().expect("temp dir");
    let library = Library::open(&Location::Sqlite(
        dir.path().join("nested").join("lib.sqlite3"),
    ))
    .await
    .expect("opens");
    (library, dir)
}

#[path = "support/postgres.rs"]
mod support_postgres;

/// A library on PostgreSQL, or `None` (see `support/postgres.rs`).
async fn postgres() -> Option<Library> {
    support_postgres::library().await
}

fn name(s: &str) -> SetupName {
    SetupName::new(s).expect("valid name")
}

fn version(setup: &str, author: &str, note: Option<&str>) -> NewVersion {
    NewVersion {
        setup: setup.to_owned(),
        author: author.to_owned(),
        note: note.map(str::to_owned),
        tags: None,
    }
}

/// Each check as an async fn of a library, run on both databases.
macro_rules! on_both {
    ($($check:ident),* $(,)?) => {
        mod on_sqlite {
            $(
                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn $check() {
                    let (library, _dir) = super::sqlite().await;
                    super::$check(library).await;
                }
            )*
        }
        mod on_postgres {
            $(
                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn $check() {
                    if let Some(library) = super::postgres().await {
                        super::$check(library).await;
                    }
                }
            )*
        }
    };
}

on_both!(
    create_get_and_versions,
    names_are_unique_regardless_of_case,
    if_match_rules,
    tags_filter_and_pagination,
    tombstone_and_restore,
    concurrent_writers_lose_nothing,
    concurrent_creators_one_wins,
    export_import_round_trip,
);

async fn create_get_and_versions(lib: Library) {
    let monza = name("Monza FP2");
    let v1 = lib
        .create(&monza, &version(r#"{"a":1}"#, "alice", None))
        .await
        .unwrap();
    assert_eq!(
        (v1.version, v1.name.as_str(), v1.author.as_str()),
        (1, "Monza FP2", "alice")
    );
    let v2 = lib
        .append(
            &monza,
            &v1.etag(),
            &version(r#"{"a":2}"#, "bob", Some("+2 clicks rear wing")),
        )
        .await
        .unwrap();
    assert_eq!(v2.version, 2);
    assert_ne!(v1.etag(), v2.etag());

    let latest = lib.get(&monza, None).await.unwrap();
    assert_eq!(latest.setup, r#"{"a":2}"#);
    assert_eq!(latest.meta, v2);
    assert_eq!(latest.meta.note.as_deref(), Some("+2 clicks rear wing"));
    let first = lib.get(&name("monza fp2"), Some(1)).await.unwrap();
    assert_eq!(
        (first.setup.as_str(), first.meta.author.as_str()),
        (r#"{"a":1}"#, "alice")
    );

    let all = lib.versions(&monza).await.unwrap();
    assert_eq!(all, vec![v1, v2]);

    match lib.get(&monza, Some(99)).await {
        Err(LibraryError::VersionNotFound {
            version: 99,
            latest: 2,
            ..
        }) => {}
        other => panic!("expected version 99 not found, got {other:?}"),
    }
    match lib.get(&name("nothing"), None).await {
        Err(LibraryError::NotFound(n)) => assert_eq!(n, "nothing"),
        other => panic!("expected not found, got {other:?}"),
    }
}

async fn names_are_unique_regardless_of_case(lib: Library) {
    lib.create(&name("Spa"), &version("{}", "a", None))
        .await
        .unwrap();
    match lib.create(&name("SPA"), &version("{}", "b", None)).await {
        Err(LibraryError::Exists(n)) => assert_eq!(n, "SPA"),
        other => panic!("expected exists, got {other:?}"),
    }
    // The name keeps its first spelling.
    assert_eq!(lib.get(&name("spa"), None).await.unwrap().meta.name, "Spa");
}

async fn if_match_rules(lib: Library) {
    let n = name("x");
    let v1 = lib
        .create(&n, &version("{\"v\":1}", "a", None))
        .await
        .unwrap();
    let v2 = lib
        .append(&n, &v1.etag(), &version("{\"v\":2}", "a", None))
        .await
        .unwrap();
    // Reusing version 1's ETag is stale: the answer carries the current version.
    match lib
        .append(&n, &v1.etag(), &version("{\"v\":3}", "a", None))
        .await
    {
        Err(LibraryError::Stale { current }) => assert_eq!(*current, v2),
        other => panic!("expected stale, got {other:?}"),
    }
    // The latest number with another content's hash is stale too.
    let forged = ETag {
        version: 2,
        hash: "0000000000000000".into(),
    };
    assert!(matches!(
        lib.append(&n, &forged, &version("{}", "a", None)).await,
        Err(LibraryError::Stale { .. })
    ));
    // A version from the future is stale, not a gap.
    let future = ETag {
        version: 7,
        ..v2.etag()
    };
    assert!(matches!(
        lib.append(&n, &future, &version("{}", "a", None)).await,
        Err(LibraryError::Stale { .. })
    ));
    // Nothing of the refused writes was kept.
    assert_eq!(lib.versions(&n).await.unwrap().len(), 2);
    assert!(matches!(
        lib.append(&name("unknown"), &v1.etag(), &version("{}", "a", None))
            .await,
        Err(LibraryError::NotFound(_))
    ));
}

async fn tags_filter_and_pagination(lib: Library) {
    // 25 set-ups, every third tagged `monza`, one tagged at creation.
    for k in 0..25 {
        let mut new = version("{}", "a", None);
        if k == 0 {
            new.tags = Some(vec!["first".into()]);
        }
        lib.create(&name(&format!("Car {k:02}")), &new)
            .await
            .unwrap();
        if k % 3 == 0 {
            let tags = lib
                .tag(
                    &name(&format!("car {k:02}")),
                    &["monza".into(), "2026".into()],
                    &[],
                )
                .await
                .unwrap();
            assert!(tags.contains(&"monza".to_string()), "{tags:?}");
        }
    }
    let other = lib
        .create(&name("Other"), &version("{}", "a", None))
        .await
        .unwrap();
    lib.append(
        &name("Other"),
        &other.etag(),
        &version("{\"v\":2}", "bob", Some("second")),
    )
    .await
    .unwrap();

    // Pages of 10 cover everything once, in order.
    let mut seen = Vec::new();
    let mut after = None;
    loop {
        let page = lib
            .list(&ListQuery {
                after: after.clone(),
                limit: 10,
                ..ListQuery::default()
            })
            .await
            .unwrap();
        assert!(page.items.len() <= 10);
        seen.extend(page.items.iter().map(|s| s.name.clone()));
        match page.next {
            Some(next) => after = Some(next),
            None => break,
        }
    }
    let mut expected: Vec<String> = (0..25).map(|k| format!("Car {k:02}")).collect();
    expected.push("Other".into());
    assert_eq!(seen, expected);
    // Each item names its latest version's author and note.
    let last = lib
        .list(&ListQuery {
            prefix: Some("other".into()),
            limit: 10,
            ..ListQuery::default()
        })
        .await
        .unwrap();
    let o = &last.items[0];
    assert_eq!(
        (
            o.latest_version,
            o.latest_author.as_str(),
            o.latest_note.as_deref()
        ),
        (2, "bob", Some("second"))
    );

    let tagged = lib
        .list(&ListQuery {
            tag: Some("monza".into()),
            limit: 100,
            ..ListQuery::default()
        })
        .await
        .unwrap();
    let names: Vec<_> = tagged.items.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "Car 00", "Car 03", "Car 06", "Car 09", "Car 12", "Car 15", "Car 18", "Car 21",
            "Car 24"
        ]
    );
    assert_eq!(tagged.items[0].tags, ["2026", "first", "monza"]);
    assert_eq!(
        (
            tagged.items[0].latest_author.as_str(),
            tagged.items[0].latest_note.as_deref()
        ),
        ("a", None)
    );
    assert_eq!(tagged.next, None);

    let prefixed = lib
        .list(&ListQuery {
            prefix: Some("CAR 1".into()),
            limit: 100,
            ..ListQuery::default()
        })
        .await
        .unwrap();
    assert_eq!(prefixed.items.len(), 10);
    // `_` in a prefix is a character, not a wildcard.
    let none = lib
        .list(&ListQuery {
            prefix: Some("car_".into()),
            limit: 100,
            ..ListQuery::default()
        })
        .await
        .unwrap();
    assert!(none.items.is_empty());

    let removed = lib
        .tag(&name("Car 00"), &[], &["monza".into(), "absent".into()])
        .await
        .unwrap();
    assert_eq!(removed, ["2026", "first"]);
    // Replacing tags with a new version.
    let head = lib.get(&name("Car 00"), None).await.unwrap().meta;
    let mut new = version("{}", "a", None);
    new.tags = Some(vec!["wet".into()]);
    lib.append(&name("Car 00"), &head.etag(), &new)
        .await
        .unwrap();
    assert_eq!(lib.tags(&name("Car 00")).await.unwrap(), ["wet"]);

    let too_many: Vec<String> = (0..40).map(|k| format!("t{k}")).collect();
    assert!(matches!(
        lib.tag(&name("Other"), &too_many, &[]).await,
        Err(LibraryError::TooManyTags(40))
    ));
    assert!(
        lib.tags(&name("Other")).await.unwrap().is_empty(),
        "refused change kept nothing"
    );
}

async fn tombstone_and_restore(lib: Library) {
    let n = name("gone");
    let v1 = lib.create(&n, &version("{}", "a", None)).await.unwrap();
    lib.delete(&n, "admin").await.unwrap();
    assert!(matches!(
        lib.get(&n, None).await,
        Err(LibraryError::Gone(_))
    ));
    assert!(matches!(lib.versions(&n).await, Err(LibraryError::Gone(_))));
    assert!(matches!(
        lib.append(&n, &v1.etag(), &version("{}", "a", None)).await,
        Err(LibraryError::Deleted(_))
    ));
    assert!(matches!(
        lib.create(&n, &version("{}", "a", None)).await,
        Err(LibraryError::Deleted(_))
    ));
    assert!(matches!(
        lib.delete(&n, "admin").await,
        Err(LibraryError::Gone(_))
    ));
    let listed = lib
        .list(&ListQuery {
            limit: 10,
            ..ListQuery::default()
        })
        .await
        .unwrap();
    assert!(listed.items.is_empty(), "a tombstone is not listed");

    assert_eq!(lib.restore(&n).await.unwrap(), v1);
    assert!(matches!(
        lib.restore(&n).await,
        Err(LibraryError::NotDeleted(_))
    ));
    assert_eq!(lib.get(&n, None).await.unwrap().meta, v1);
    assert!(matches!(
        lib.restore(&name("never")).await,
        Err(LibraryError::NotFound(_))
    ));
}

/// Many writers, each reading the latest version and saving the next with its ETag:
/// every acknowledged write is a version, every refusal is a 412 (`Stale`), the
/// versions are consecutive and each holds what its writer sent.
async fn concurrent_writers_lose_nothing(lib: Library) {
    let n = name("contended");
    lib.create(&n, &version("{\"w\":\"init\"}", "init", None))
        .await
        .unwrap();
    let lib = Arc::new(lib);
    let mut tasks = Vec::new();
    for w in 0..8 {
        let lib = lib.clone();
        let n = n.clone();
        tasks.push(tokio::spawn(async move {
            let (mut acked, mut stale) = (Vec::new(), 0);
            for k in 0..6 {
                let head = lib.get(&n, None).await.unwrap().meta;
                let body = format!("{{\"w\":\"{w}-{k}\"}}");
                match lib
                    .append(&n, &head.etag(), &version(&body, &format!("w{w}"), None))
                    .await
                {
                    Ok(meta) => acked.push((meta.version, body)),
                    Err(LibraryError::Stale { .. }) => stale += 1,
                    Err(other) => panic!("writer {w}: {other}"),
                }
            }
            (acked, stale)
        }));
    }
    let mut acked = Vec::new();
    let mut stale = 0;
    for t in tasks {
        let (a, s) = t.await.unwrap();
        acked.extend(a);
        stale += s;
    }
    assert_eq!(acked.len() + stale, 48);
    let versions = lib.versions(&n).await.unwrap();
    let numbers: Vec<i64> = versions.iter().map(|v| v.version).collect();
    assert_eq!(
        numbers,
        (1..=i64::try_from(acked.len()).unwrap() + 1).collect::<Vec<_>>()
    );
    for (v, body) in &acked {
        assert_eq!(
            &lib.get(&n, Some(*v)).await.unwrap().setup,
            body,
            "version {v}"
        );
    }
    let distinct: BTreeSet<i64> = acked.iter().map(|(v, _)| *v).collect();
    assert_eq!(distinct.len(), acked.len(), "no version acknowledged twice");
}

async fn concurrent_creators_one_wins(lib: Library) {
    let lib = Arc::new(lib);
    let tasks: Vec<_> = (0..6)
        .map(|w| {
            let lib = lib.clone();
            tokio::spawn(async move {
                lib.create(
                    &name(if w % 2 == 0 { "Race" } else { "RACE" }),
                    &version("{}", &format!("w{w}"), None),
                )
                .await
            })
        })
        .collect();
    let mut created = 0;
    for t in tasks {
        match t.await.unwrap() {
            Ok(_) => created += 1,
            Err(LibraryError::Exists(_)) => {}
            Err(other) => panic!("{other}"),
        }
    }
    assert_eq!(created, 1);
    assert_eq!(lib.versions(&name("race")).await.unwrap().len(), 1);
}

#[tokio::test]
async fn sqlite_is_in_wal_mode_and_migrating_again_applies_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let location = Location::Sqlite(dir.path().join("lib.sqlite3"));
    let lib = Library::connect(&location).await.unwrap();
    assert_eq!(lib.migrate().await.unwrap(), [1]);
    assert_eq!(lib.migrate().await.unwrap(), Vec::<i64>::new());
    lib.close().await;
    let again = Library::open(&location).await.unwrap();
    assert_eq!(again.migrate().await.unwrap(), Vec::<i64>::new());
    let pool = sqlx::AnyPool::connect(&format!(
        "sqlite://{}",
        dir.path().join("lib.sqlite3").display()
    ))
    .await
    .unwrap();
    let mode: String = sqlx::query_scalar("PRAGMA journal_mode")
        .fetch_one(&pool)
        .await
        .unwrap();
    assert_eq!(mode, "wal");
}

/// The writer of [`crash_safety`], run in a child process: saves versions of `crash`
/// forever, printing `acked N <sha256>` after each commit.
#[tokio::test]
async fn crash_writer() {
    let Ok(path) = std::env::var("GRIPMAP_CRASH_WRITER_DB") else {
        return; // Only as crash_safety's child.
    };
    let lib = Library::open(&Location::Sqlite(path.into())).await.unwrap();
    let n = name("crash");
    let mut head = match lib.get(&n, None).await {
        Ok(v) => v.meta,
        Err(LibraryError::NotFound(_)) => lib
            .create(&n, &version("{\"k\":0}", "w", None))
            .await
            .unwrap(),
        Err(e) => panic!("{e}"),
    };
    println!("acked {} {}", head.version, head.sha256);
    loop {
        // A few kB per version so a kill often lands inside a write.
        let body = format!(
            "{{\"k\":{},\"pad\":\"{}\"}}",
            head.version + 1,
            "x".repeat(4000)
        );
        head = lib
            .append(&n, &head.etag(), &version(&body, "w", None))
            .await
            .unwrap();
        println!("acked {} {}", head.version, head.sha256);
    }
}

/// A writer killed with SIGKILL at varying moments, restarted each time: every
/// version acknowledged before a kill is there and intact, and the file passes
/// `PRAGMA integrity_check`.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn crash_safety() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("crash.sqlite3");
    let mut acked: Vec<(i64, String)> = Vec::new();
    for round in 0..6 {
        let mut child = Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "crash_writer", "--nocapture", "--test-threads=1"])
            .env("GRIPMAP_CRASH_WRITER_DB", &db)
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        // Kill after a varying number of acknowledgements (not a timer: the count
        // is what the test bounds).
        let kill_after = 5 + round * 7;
        let mut seen = 0;
        for line in lines.by_ref() {
            let line = line.unwrap();
            let Some(rest) = line.strip_prefix("acked ") else {
                continue;
            };
            let (v, sha) = rest.split_once(' ').unwrap();
            acked.push((v.parse().unwrap(), sha.to_owned()));
            seen += 1;
            if seen == kill_after {
                child.kill().unwrap(); // SIGKILL on Unix
                break;
            }
        }
        child.wait().unwrap();
    }
    let lib = Library::open(&Location::Sqlite(db.clone())).await.unwrap();
    let versions = lib.versions(&name("crash")).await.unwrap();
    for (v, sha) in &acked {
        let stored = lib.get(&name("crash"), Some(*v)).await.unwrap();
        assert_eq!(&stored.meta.sha256, sha, "version {v}");
        assert_eq!(
            &gripmap::request::tyre::sha256_hex(&stored.setup),
            sha,
            "version {v} intact"
        );
    }
    let last = acked.iter().map(|(v, _)| *v).max().unwrap();
    assert!(
        versions.len() as i64 >= last,
        "{} versions, {last} acknowledged",
        versions.len()
    );
    let numbers: Vec<i64> = versions.iter().map(|v| v.version).collect();
    assert_eq!(numbers, (1..=versions.len() as i64).collect::<Vec<_>>());
    lib.close().await;
    let pool = sqlx::AnyPool::connect(&format!("sqlite://{}", db.display()))
        .await
        .unwrap();
    let check = sqlx::query("PRAGMA integrity_check")
        .fetch_one(&pool)
        .await
        .unwrap();
    assert_eq!(check.try_get::<String, _>(0).unwrap(), "ok");
}

/// Export, import into a fresh SQLite library, export again: the same bytes (so a
/// PostgreSQL library moves to SQLite and back exactly); a tampered or partial file
/// imports nothing.
async fn export_import_round_trip(lib: Library) {
    let a = name("Alpha");
    let v1 = lib
        .create(&a, &version("{\"x\": 1.5e-7}", "alice", Some("é ünïcode")))
        .await
        .unwrap();
    lib.append(&a, &v1.etag(), &version("{\"x\":2}", "bob", None))
        .await
        .unwrap();
    lib.tag(&a, &["t1".into(), "t2".into()], &[]).await.unwrap();
    lib.create(&name("Beta"), &version("{}", "c", None))
        .await
        .unwrap();
    lib.delete(&name("Beta"), "admin").await.unwrap();
    lib.add_token("ci", gripmap::library::Role::Write)
        .await
        .unwrap();
    lib.add_token("old", gripmap::library::Role::Read)
        .await
        .unwrap();
    lib.revoke_token("old").await.unwrap();
    let exported = lib.export().await.unwrap();
    assert_eq!(exported.lines().count(), 2 + 3 + 2, "{exported}");
    assert!(!exported.contains("gm_"), "no token in an export");

    let (fresh, _dir) = sqlite().await;
    assert_eq!(fresh.import(&exported).await.unwrap(), 7);
    assert_eq!(fresh.export().await.unwrap(), exported);
    assert_eq!(
        fresh.get(&a, Some(1)).await.unwrap().setup,
        "{\"x\": 1.5e-7}"
    );
    assert!(matches!(
        fresh.get(&name("beta"), None).await,
        Err(LibraryError::Gone(_))
    ));
    // Not into a library that has data.
    assert!(matches!(
        fresh.import(&exported).await,
        Err(LibraryError::Import { line: 0, .. })
    ));

    let (other, _dir2) = sqlite().await;
    let tampered = exported.replacen("{\\\"x\\\":2}", "{\\\"x\\\":3}", 1);
    assert_ne!(tampered, exported);
    assert!(matches!(
        other.import(&tampered).await,
        Err(LibraryError::Import { line: 3, .. })
    ));
    let partial: String = exported.lines().take(2).map(|l| format!("{l}\n")).collect();
    assert!(matches!(
        other.import(&partial).await,
        Err(LibraryError::Import { line: 0, .. })
    ));
    assert!(
        other.export().await.unwrap().is_empty(),
        "a refused import leaves nothing"
    );
}

#[tokio::test]
async fn sqlite_backup_is_a_consistent_copy() {
    let (lib, dir) = sqlite().await;
    let n = name("kept");
    let v1 = lib
        .create(&n, &version("{\"a\":1}", "w", None))
        .await
        .unwrap();
    lib.append(&n, &v1.etag(), &version("{\"a\":2}", "w", None))
        .await
        .unwrap();
    let copy = dir.path().join("copy.sqlite3");
    lib.backup(&copy).await.unwrap();
    let restored = Library::open(&Location::Sqlite(copy)).await.unwrap();
    assert_eq!(
        restored.export().await.unwrap(),
        lib.export().await.unwrap()
    );
}
