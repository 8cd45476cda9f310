<?xml version="1.0"?>
<!-- Maps the schema locations OGC's KML 2.2 schema imports to the copies beside it, so that xmllint validates offline. -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
  <system systemId="http://docs.oasis-open.org/election/external/xAL.xsd" uri="xAL.xsd"/>
  <uri name="http://docs.oasis-open.org/election/external/xAL.xsd" uri="xAL.xsd"/>
</catalog>
