//! Process-wide shared values, computed once per key and read by every thread.

use std::collections::HashMap;
use std::hash::Hash;
use std::sync::{Arc, OnceLock, RwLock};

/// A map from keys to shared values, filled on first use (a `static`). A value is computed
/// outside the lock; when two threads compute the same key at once, the first stored wins.
/// With a `limit`, the map is cleared when it holds that many entries (a sweep over many
/// advance ratios).
pub(crate) struct Memo<K, V> {
    map: OnceLock<RwLock<HashMap<K, Arc<V>>>>,
    limit: Option<usize>,
}

impl<K: Eq + Hash + Copy, V> Memo<K, V> {
    pub(crate) const fn new(limit: Option<usize>) -> Self {
        Self {
            map: OnceLock::new(),
            limit,
        }
    }

    /// The value of `key`, computed by `make` if it is not stored yet (an error is not
    /// stored).
    pub(crate) fn get_or_try<E>(
        &self,
        key: K,
        make: impl FnOnce() -> Result<V, E>,
    ) -> Result<Arc<V>, E> {
        let map = self.map.get_or_init(|| RwLock::new(HashMap::new()));
        if let Some(hit) = map.read().ok().and_then(|m| m.get(&key).cloned()) {
            return Ok(hit);
        }
        let value = Arc::new(make()?);
        let Ok(mut m) = map.write() else {
            return Ok(value);
        };
        if self.limit.is_some_and(|limit| m.len() >= limit) {
            m.clear();
        }
        Ok(m.entry(key).or_insert(value).clone())
    }

    /// The value of `key`, computed by `make` if it is not stored yet.
    pub(crate) fn get_or_make(&self, key: K, make: impl FnOnce() -> V) -> Arc<V> {
        match self.get_or_try(key, || Ok::<V, std::convert::Infallible>(make())) {
            Ok(v) => v,
            Err(never) => match never {},
        }
    }
}
