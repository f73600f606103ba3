"""Which SUMO nodes make one intersection: a single node, a named list, a roundabout, or a node's near cluster.

A junction spec is a string, so that catalogues and command lines can hold it:

- `J`: the node `J` alone (every intersection of the original library);
- `J1,J2,J3`: these nodes together (a dual-carriageway crossing, a staggered junction);
- `roundabout:J`: the nodes of the SUMO `<roundabout>` element that holds node `J`;
- `around:J:R:D`: `J` and every node within `R` m of it that is joined to the cluster by a road
  shorter than `D` m (the cluster grows along such roads, so a node behind a long road stays out).

The cluster's exits are the roads that leave it, its entrances the roads that enter it; the roads
between two of its nodes are inner roads, driven through. Works on a parsed sumolib net and imports
no sumolib itself.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from netgen.errors import InputError

ROUNDABOUT_PREFIX = "roundabout:"
AROUND_PREFIX = "around:"


@dataclass(frozen=True)
class Cluster:
    """The nodes of one intersection (ids, sorted), and what kind of place they are."""

    node_ids: tuple[str, ...]
    kind: str  # "node" (one node), "roundabout" (the nodes of a <roundabout>, and any others), or "nodes"

    @property
    def is_single(self) -> bool:
        return len(self.node_ids) == 1


def is_cluster_spec(spec: str) -> bool:
    """Whether a junction spec names more than a plain node id."""
    return "," in spec or spec.startswith((ROUNDABOUT_PREFIX, AROUND_PREFIX))


def resolve_cluster(net, spec: str, where: str) -> Cluster:
    """The cluster a junction spec names in `net` (a sumolib Net); InputError, naming `where`, if it is not one."""
    spec = str(spec)
    if spec.startswith(ROUNDABOUT_PREFIX):
        cluster = _roundabout(net, spec[len(ROUNDABOUT_PREFIX):], where)
    elif spec.startswith(AROUND_PREFIX):
        cluster = _around(net, spec[len(AROUND_PREFIX):], where)
    else:
        ids = [s.strip() for s in spec.split(",")] if "," in spec else [spec]
        if any(not i for i in ids):
            raise InputError(f"{where}: junction spec {spec!r} has an empty node id")
        _check_nodes(net, ids, where, "")
        cluster = Cluster(tuple(sorted(set(ids))), "node" if len(set(ids)) == 1 else "nodes")
    if not cluster.is_single:
        _check_connected(net, cluster.node_ids, where)
    # Nodes holding a whole <roundabout> (with its bypass nodes, say) are a roundabout too.
    if cluster.kind == "nodes" and any(r.getNodes() and set(r.getNodes()) <= set(cluster.node_ids)
                                       for r in net.getRoundabouts()):
        cluster = Cluster(cluster.node_ids, "roundabout")
    return cluster


def _check_nodes(net, ids, where: str, what: str) -> None:
    missing = [i for i in ids if not net.hasNode(i)]
    if missing:
        shown = ", ".join(repr(m) for m in missing[:3])
        raise InputError(f"{where}: {what}no junction {shown} in this network"
                         + (f" (and {len(missing) - 3} more)" if len(missing) > 3 else ""))


def _roundabout(net, node_id: str, where: str) -> Cluster:
    rings = net.getRoundabouts()
    if not rings:
        raise InputError(f"{where}: the network has no <roundabout> element")
    holding = [r for r in rings if node_id in r.getNodes()]
    if not holding:
        raise InputError(f"{where}: no <roundabout> holds junction {node_id!r}")
    nodes = holding[0].getNodes()
    _check_nodes(net, nodes, where, "the <roundabout> of " + repr(node_id) + " names ")
    return Cluster(tuple(sorted(set(nodes))), "roundabout")


def _around(net, text: str, where: str) -> Cluster:
    parts = text.rsplit(":", 2)
    try:
        node_id, radius_m, max_edge_m = parts[0], float(parts[1]), float(parts[2])
    except (IndexError, ValueError):
        raise InputError(f"{where}: junction spec 'around:{text}' must read around:NODE:RADIUS_M:MAX_EDGE_M") from None
    if radius_m <= 0 or max_edge_m <= 0:
        raise InputError(f"{where}: around:{text}: radius and road length must be positive")
    _check_nodes(net, [node_id], where, "")
    centre = np.asarray(net.getNode(node_id).getCoord()[:2], dtype=float)
    found, todo = {node_id}, [node_id]
    while todo:
        node = net.getNode(todo.pop())
        for edge in list(node.getOutgoing()) + list(node.getIncoming()):
            if edge.getFunction() != "" or edge.getLength() >= max_edge_m:
                continue
            for other in (edge.getFromNode(), edge.getToNode()):
                oid = other.getID()
                xy = np.asarray(other.getCoord()[:2], dtype=float)
                if oid not in found and other.getType() not in ("dead_end",) and np.linalg.norm(xy - centre) <= radius_m:
                    found.add(oid)
                    todo.append(oid)
    return Cluster(tuple(sorted(found)), "node" if len(found) == 1 else "nodes")


def inner_edges(net, node_ids) -> list:
    """The normal edges that run between two nodes of the cluster, in id order."""
    inside = set(node_ids)
    return sorted((e for e in net.getEdges(withInternal=False)
                   if e.getFromNode().getID() in inside and e.getToNode().getID() in inside),
                  key=lambda e: e.getID())


def _check_connected(net, node_ids: tuple[str, ...], where: str) -> None:
    """Every node reaches every other along inner roads (either direction)."""
    links: dict[str, set[str]] = {n: set() for n in node_ids}
    for e in inner_edges(net, node_ids):
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        links[a].add(b)
        links[b].add(a)
    seen, todo = {node_ids[0]}, [node_ids[0]]
    while todo:
        for nxt in links[todo.pop()] - seen:
            seen.add(nxt)
            todo.append(nxt)
    apart = [n for n in node_ids if n not in seen]
    if apart:
        raise InputError(f"{where}: the cluster is not connected: no road inside it joins {node_ids[0]!r} "
                         f"to {', '.join(repr(a) for a in apart[:3])}")


def near_clusters(net, max_road_m: float) -> list[tuple[str, ...]]:
    """Groups of two or more junction nodes joined by car roads shorter than `max_road_m` (ids sorted).

    Only roads a passenger car may drive join: a footway or cycle path between two junctions of a city
    network does not make them one intersection (and the cut, which keeps car roads, would split them)."""
    nodes = [n.getID() for n in net.getNodes() if n.getType() not in ("internal", "dead_end")]
    parent = {n: n for n in nodes}

    def find(n: str) -> str:
        while parent[n] != n:
            parent[n] = parent[parent[n]]
            n = parent[n]
        return n

    for e in net.getEdges(withInternal=False):
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        car_road = e.getFunction() == "" and any(lane.allows("passenger") for lane in e.getLanes())
        if car_road and a != b and a in parent and b in parent and e.getLength() < max_road_m:
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
    groups: dict[str, list[str]] = {}
    for n in nodes:
        groups.setdefault(find(n), []).append(n)
    return sorted(tuple(sorted(g)) for g in groups.values() if len(g) > 1)


def roundabout_specs(net) -> list[str]:
    """A spec for every `<roundabout>` of the network, named by its first node id."""
    return sorted(ROUNDABOUT_PREFIX + sorted(r.getNodes())[0] for r in net.getRoundabouts() if r.getNodes())
