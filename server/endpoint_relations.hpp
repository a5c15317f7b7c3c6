// SimRip — GET /v1/relations: which objects stand in a spatial relation, seen by a viewer.
#pragma once

#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! GET /v1/relations?t=T&relation=R&viewer=V&ref=REF[&ref2=REF2][&eye=x,y,z][&look=x,y,z]:
//! {"t","tick","viewer","relation","ref"[,"ref2"],"frame","objects":[{"id","score",...}]}, best
//! first. viewer is user, robot, top, an object id (with look), or eye (which may be left out)
//! with eye and look;
//! ref (default viewer) and ref2 (between only) are viewer or object ids.
Response RelationsEndpoint(const QueryService& service, const QueryParams& params);

}  // namespace simrip
