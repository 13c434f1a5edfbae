#include "executor/postgres_schema.hpp"

namespace tandem::executor::postgres {
namespace {

// Version 1. Everything lives in schema `tandem`. Nobody but its owner may change a
// table: a writer's one way in is tandem.write(), a SECURITY DEFINER function that
// checks, in the database itself, that the connected role may act as the writer it
// names (it is that role or a member of it) and that the site's permissions (as
// `tandem blackboard setup` installed them) let that writer write that value. Each call
// bumps the flag's version under its row lock, appends to the audit log (refused
// writes too) and notifies listeners at commit. A request id makes a retried write
// idempotent: a write whose reply was lost to a broken connection is not applied twice.
constexpr const char* kVersion1 = R"sql(
CREATE SCHEMA tandem;
CREATE TABLE tandem.schema_version (version integer NOT NULL);
INSERT INTO tandem.schema_version VALUES (0);
CREATE TABLE tandem.flags (
  name text PRIMARY KEY,
  type text NOT NULL,
  value text NOT NULL,
  version bigint NOT NULL,
  sim_time double precision NOT NULL,
  writer text NOT NULL,
  wall_time timestamptz NOT NULL DEFAULT clock_timestamp());
CREATE TABLE tandem.audit (
  id bigserial PRIMARY KEY,
  name text NOT NULL,
  type text NOT NULL,
  value text NOT NULL,
  version bigint NOT NULL,
  sim_time double precision NOT NULL,
  wall_time timestamptz NOT NULL DEFAULT clock_timestamp(),
  writer text NOT NULL,
  accepted boolean NOT NULL,
  reason text NOT NULL,
  request text UNIQUE);
-- Who may write what: LIKE patterns (from the site's globs) and, when set, the values
-- allowed, each as 'type:text'.
CREATE TABLE tandem.write_grants (
  writer text NOT NULL,
  pattern text NOT NULL,
  vals text[]);
CREATE TABLE tandem.default_flags (name text PRIMARY KEY, owner text NOT NULL);
CREATE TABLE tandem.machines (id text PRIMARY KEY);
CREATE TABLE tandem.settings (machines_reset_default_flags boolean NOT NULL);
INSERT INTO tandem.settings VALUES (false);

CREATE FUNCTION tandem.refusal(p_writer text, p_flag text, p_type text, p_value text)
RETURNS text LANGUAGE plpgsql STABLE SET search_path = tandem, pg_temp AS $fn$
DECLARE
  d_owner text;
BEGIN
  SELECT d.owner INTO d_owner FROM default_flags d WHERE d.name = p_flag;
  IF FOUND THEN
    IF d_owner = p_writer THEN RETURN NULL; END IF;
    IF (SELECT s.machines_reset_default_flags FROM settings s LIMIT 1)
       AND EXISTS (SELECT 1 FROM machines m WHERE m.id = p_writer)
       AND p_type = 'bool' AND p_value = 'false' THEN
      RETURN NULL;
    END IF;
    RETURN p_flag || ' is a default flag owned by ''' || d_owner || '''; '''
           || p_writer || ''' may not write it';
  END IF;
  IF EXISTS (SELECT 1 FROM write_grants g WHERE g.writer = p_writer
             AND p_flag LIKE g.pattern ESCAPE '\'
             AND (g.vals IS NULL OR (p_type || ':' || p_value) = ANY (g.vals))) THEN
    RETURN NULL;
  END IF;
  IF EXISTS (SELECT 1 FROM write_grants g WHERE g.writer = p_writer
             AND p_flag LIKE g.pattern ESCAPE '\') THEN
    RETURN '''' || p_writer || ''' may write ' || p_flag || ' but not the value ' || p_value;
  END IF;
  RETURN 'no write rule lets ''' || p_writer || ''' write ' || p_flag;
END
$fn$;

CREATE FUNCTION tandem.write(p_request text, p_flag text, p_type text, p_value text,
                             p_sim_time double precision, p_writer text,
                             OUT out_version bigint, OUT out_refusal text)
LANGUAGE plpgsql SECURITY DEFINER SET search_path = tandem, pg_temp AS $fn$
DECLARE
  prior record;
BEGIN
  IF p_request IS NOT NULL THEN
    SELECT a.version AS ver, a.accepted AS ok, a.reason AS why INTO prior
      FROM audit a WHERE a.request = p_request;
    IF FOUND THEN
      out_version := prior.ver;
      out_refusal := CASE WHEN prior.ok THEN NULL ELSE prior.why END;
      RETURN;
    END IF;
  END IF;
  out_version := 0;
  IF p_type NOT IN ('bool', 'int', 'double', 'string') THEN
    out_refusal := 'unknown value type ''' || p_type || '''';
  ELSIF NOT EXISTS (SELECT 1 FROM pg_roles r WHERE r.rolname = p_writer) THEN
    out_refusal := 'no database role ''' || p_writer
                   || ''' (tandem blackboard setup creates one per writer)';
  ELSIF NOT pg_has_role(session_user, p_writer, 'MEMBER') THEN
    out_refusal := 'the connection''s role ''' || session_user || ''' may not write as '''
                   || p_writer || '''';
  ELSE
    out_refusal := refusal(p_writer, p_flag, p_type, p_value);
  END IF;
  IF out_refusal IS NULL THEN
    INSERT INTO flags AS f (name, type, value, version, sim_time, writer)
      VALUES (p_flag, p_type, p_value, 1, p_sim_time, p_writer)
      ON CONFLICT (name) DO UPDATE SET type = EXCLUDED.type, value = EXCLUDED.value,
        version = f.version + 1, sim_time = EXCLUDED.sim_time, writer = EXCLUDED.writer,
        wall_time = clock_timestamp()
      RETURNING f.version INTO out_version;
    PERFORM pg_notify('tandem_flags', json_build_object(
      'name', p_flag, 'type', p_type, 'value', p_value, 'version', out_version,
      'sim_time', p_sim_time, 'writer', p_writer)::text);
  END IF;
  INSERT INTO audit (name, type, value, version, sim_time, writer, accepted, reason, request)
    VALUES (p_flag, p_type, p_value, out_version, p_sim_time, p_writer, out_refusal IS NULL,
            coalesce(out_refusal, ''), p_request);
END
$fn$;

REVOKE ALL ON SCHEMA tandem FROM PUBLIC;
GRANT USAGE ON SCHEMA tandem TO PUBLIC;
REVOKE ALL ON ALL TABLES IN SCHEMA tandem FROM PUBLIC;
GRANT SELECT ON tandem.flags, tandem.audit, tandem.schema_version, tandem.write_grants,
  tandem.default_flags TO PUBLIC;
REVOKE ALL ON FUNCTION tandem.refusal(text, text, text, text) FROM PUBLIC;
REVOKE ALL ON FUNCTION tandem.write(text, text, text, text, double precision, text) FROM PUBLIC;
GRANT EXECUTE ON FUNCTION tandem.write(text, text, text, text, double precision, text) TO PUBLIC;
)sql";

}  // namespace

const std::vector<const char*>& migrations() {
  static const std::vector<const char*> all = {kVersion1};
  return all;
}

}  // namespace tandem::executor::postgres
