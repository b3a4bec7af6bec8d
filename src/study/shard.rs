//! A deterministic share of a study's points for one job of a scheduler
//! array: shard `i` of `n` takes the points `p` with `p mod n = i - 1`
//! (round robin, so every shard gets a like mix of the design).

use super::StudyError;

/// Shard `index` (1-based) of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based index i.
    pub index: usize,
    /// Number of shards n.
    pub count: usize,
}

impl Shard {
    /// Parse `i/n` with 1 <= i <= n.
    pub fn parse(text: &str) -> Result<Shard, StudyError> {
        let bad = || StudyError::BadShard { text: text.to_string() };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) =
            (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// True when point `p` (0-based) belongs to this shard.
    pub fn contains(&self, p: usize) -> bool {
        p % self.count == self.index - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_points() {
        let shards: Vec<Shard> = (1..=3).map(|i| Shard::parse(&format!("{i}/3")).unwrap()).collect();
        for p in 0..50 {
            assert_eq!(shards.iter().filter(|s| s.contains(p)).count(), 1);
        }
        for bad in ["3/2", "0/2", "1/0", "a/b", "2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
