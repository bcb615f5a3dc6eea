//! A library in a new PostgreSQL database, for the test binaries that run the library
//! on both databases (`tests/library.rs`, `tests/http/`): included by path, one copy.

use gripmap::library::{Library, Location};

/// A library in a new database on the server `GRIPMAP_TEST_DATABASE_URL` names, or
/// `None` (with a message) when it names none; with `GRIPMAP_REQUIRE_POSTGRES` set
/// (CI) a missing URL fails instead.
pub async fn library() -> Option<Library> {
    let Ok(server) = std::env::var("GRIPMAP_TEST_DATABASE_URL") else {
        assert!(
            std::env::var_os("GRIPMAP_REQUIRE_POSTGRES").is_none(),
            "GRIPMAP_REQUIRE_POSTGRES is set but GRIPMAP_TEST_DATABASE_URL is not"
        );
        eprintln!(
            "SKIPPED on PostgreSQL: set GRIPMAP_TEST_DATABASE_URL=postgres://user@host:port/db \
             to run the library tests against a server"
        );
        return None;
    };
    sqlx::any::install_default_drivers();
    let admin = sqlx::AnyPool::connect(&server)
        .await
        .expect("the test server answers");
    // A database per test: the name is ours, not input.
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes).expect("random");
    let db = format!("gripmap_test_{}", hex::encode(bytes));
    sqlx::query(&format!("CREATE DATABASE {db}"))
        .execute(&admin)
        .await
        .expect("creates a test database");
    admin.close().await;
    let (base, _) = server.rsplit_once('/').expect("a URL with a database");
    let library = Library::open(&Location::Postgres(format!("{base}/{db}")))
        .await
        .expect("opens");
    Some(library)
}
