//! Node path -> node id without a second copy of every path: a map from the path's 64-bit
//! hash to the node, checked against the node's own path (at 700k nodes a
//! `HashMap<String, NodeId>` held 54 MB; this holds 16 MB).
use crate::engine::fasthash::{FastMap, FxHasher};
use std::hash::{BuildHasher, BuildHasherDefault};

/// Index of node paths; the paths themselves live in the nodes.
#[derive(Default)]
pub(crate) struct PathIndex {
    by_hash: FastMap<u64, u32>,
    /// Paths whose hash was already taken by a different path (normally empty).
    collided: FastMap<Box<str>, u32>,
}

fn hash(path: &str) -> u64 {
    BuildHasherDefault::<FxHasher>::default().hash_one(path)
}

impl PathIndex {
    /// Indexes `paths` (node id = position); `Err((later, earlier))` for the first path
    /// that repeats an earlier one.
    pub(crate) fn build(paths: &[String]) -> Result<PathIndex, (usize, usize)> {
        let mut ix = PathIndex {
            by_hash: FastMap::with_capacity_and_hasher(paths.len(), Default::default()),
            collided: FastMap::default(),
        };
        for (i, p) in paths.iter().enumerate() {
            match ix.by_hash.entry(hash(p)) {
                std::collections::hash_map::Entry::Vacant(e) => {
                    e.insert(i as u32);
                }
                std::collections::hash_map::Entry::Occupied(e) => {
                    let first = *e.get() as usize;
                    if paths[first] == *p {
                        return Err((i, first));
                    }
                    if let Some(&f) = ix.collided.get(p.as_str()) {
                        return Err((i, f as usize));
                    }
                    ix.collided.insert(p.as_str().into(), i as u32);
                }
            }
        }
        Ok(ix)
    }

    /// The node with this path; `path_of` gives a node's path.
    pub(crate) fn get<'a>(&self, path: &str, path_of: impl Fn(usize) -> &'a str) -> Option<usize> {
        if let Some(&i) = self.by_hash.get(&hash(path))
            && path_of(i as usize) == path
        {
            return Some(i as usize);
        }
        self.collided.get(path).map(|&i| i as usize)
    }

    /// Renumbers every node: `new_id[old]`.
    pub(crate) fn renumber(&mut self, new_id: &[usize]) {
        for v in self.by_hash.values_mut().chain(self.collided.values_mut()) {
            *v = new_id[*v as usize] as u32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_every_path_and_refuses_duplicates() {
        let paths: Vec<String> = (0..5000).map(|i| format!("design-{i:05}/s1")).collect();
        let ix = PathIndex::build(&paths).unwrap();
        for (i, p) in paths.iter().enumerate() {
            assert_eq!(ix.get(p, |j| &paths[j]), Some(i));
        }
        assert_eq!(ix.get("design-99999/s1", |j| &paths[j]), None);
        let mut dup = paths.clone();
        dup.push("design-00007/s1".into());
        assert_eq!(PathIndex::build(&dup).err(), Some((5000, 7)));
    }

    #[test]
    fn colliding_hashes_still_resolve() {
        // Force a collision by hand: put a second path under an occupied hash.
        let paths = ["a".to_string(), "b".to_string()];
        let mut ix = PathIndex::build(&paths[..1]).unwrap();
        ix.collided.insert("b".into(), 1);
        ix.by_hash.insert(hash("b"), 0); // "b"'s hash now points at "a"
        assert_eq!(ix.get("b", |j| &paths[j]), Some(1));
        assert_eq!(ix.get("a", |j| &paths[j]), Some(0));
        assert_eq!(ix.get("c", |j| &paths[j]), None);
    }
}
